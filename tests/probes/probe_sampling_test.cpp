// Run-time probe lookup: own values at probes, monotone shadow, invalid probes,
// clamping, degenerate grids, the all-invalid rule, several grids.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "cooker/probes/encode_probes.h"
#include "runtime/math/probe_codec.h"
#include "runtime/math/probe_sampling.h"

namespace {

using namespace glim::math;
using glim::format::ProbeGrid;

struct ProbeValue {
  Sh1Rgb sh;
  float shadow = 1.0f;
  bool valid = true;
};

ProbeGrid makeGrid(glm::uvec3 counts, glm::vec3 origin, glm::vec3 spacing,
                   const std::function<ProbeValue(glm::uvec3)>& value) {
  ProbeGrid g;
  g.origin = {origin.x, origin.y, origin.z};
  g.spacing = {spacing.x, spacing.y, spacing.z};
  g.counts = {counts.x, counts.y, counts.z};
  for (uint32_t z = 0; z < counts.z; ++z)
    for (uint32_t y = 0; y < counts.y; ++y)
      for (uint32_t x = 0; x < counts.x; ++x) {
        ProbeValue v = value({x, y, z});
        g.probes.push_back(encodeProbe(v.sh, v.shadow, v.valid));
      }
  return g;
}

Sh1Rgb grey(float l0, float l1y = 0.0f) {
  Sh1Rgb s;
  s.c[0] = glm::vec3(l0);
  s.c[1] = glm::vec3(l1y);
  return s;
}

glm::vec3 probePosition(const ProbeGrid& g, glm::uvec3 c) {
  return {g.origin[0] + float(c.x) * g.spacing[0], g.origin[1] + float(c.y) * g.spacing[1],
          g.origin[2] + float(c.z) * g.spacing[2]};
}

void expectSame(const ProbeSample& a, const ProbeSample& b, float tol = 1e-5f) {
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a.sh.c[size_t(i)][c], b.sh.c[size_t(i)][c], tol * (1.0f + std::fabs(b.sh.c[size_t(i)][c])));
  EXPECT_NEAR(a.shadow, b.shadow, tol);
}

ProbeValue randomValue(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  ProbeValue v;
  const glm::vec3 colour(0.1f + u(rng), 0.1f + u(rng), 0.1f + u(rng));
  const float l0 = 0.1f + 10.0f * u(rng);
  const glm::vec3 l1 = (glm::vec3(u(rng), u(rng), u(rng)) * 2.0f - 1.0f) * l0;
  v.sh.c = {l0 * colour, l1.y * colour, l1.z * colour, l1.x * colour};
  v.shadow = u(rng) < 0.5f ? 0.0f : 1.0f;
  return v;
}

TEST(ProbeSampling, ReturnsAProbesOwnValuesAtItsPosition) {
  std::mt19937 rng(3);
  ProbeGrid g = makeGrid({4, 3, 2}, {-1.0f, 0.5f, 2.0f}, {2.0f, 1.5f, 3.0f}, [&](glm::uvec3) { return randomValue(rng); });
  for (uint32_t z = 0; z < 2; ++z)
    for (uint32_t y = 0; y < 3; ++y)
      for (uint32_t x = 0; x < 4; ++x) {
        const size_t i = x + 4 * (y + 3 * z);
        ProbeSample want;
        want.sh = probeRgb(decodeProbe(g.probes[i]));
        want.shadow = decodeProbe(g.probes[i]).shadow;
        SCOPED_TRACE(testing::Message() << "probe " << x << "," << y << "," << z);
        const ProbeSample got = sampleProbes(g, probePosition(g, {x, y, z}));
        expectSame(got, want);
        EXPECT_GE(got.validProbes, 1);
      }
}

TEST(ProbeSampling, ShadowIsMonotoneAcrossAShadowBoundary) {
  // Lit for x <= 2, shadowed beyond; some probes (never a whole cell) invalid.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (bool withInvalid : {false, true}) {
    ProbeGrid g = makeGrid({6, 3, 3}, glm::vec3(0.0f), glm::vec3(1.0f), [&](glm::uvec3 c) {
      ProbeValue v;
      v.sh = grey(1.0f);
      v.shadow = c.x <= 2 ? 1.0f : 0.0f;
      v.valid = !(withInvalid && (c.x + c.y + c.z) % 4 == 1);
      return v;
    });
    for (int line = 0; line < 50; ++line) {
      const float y = u(rng) * 2.0f, z = u(rng) * 2.0f;
      float previous = 2.0f;
      for (int s = 0; s <= 500; ++s) {
        const float x = -0.5f + 6.0f * float(s) / 500.0f;
        const float v = sampleProbes(g, {x, y, z}).shadow;
        ASSERT_LE(v, previous + 1e-6f) << "x " << x << " y " << y << " z " << z << " invalid " << withInvalid;
        previous = v;
      }
      EXPECT_NEAR(sampleProbes(g, {0.0f, y, z}).shadow, 1.0f, 1e-6f);
      EXPECT_NEAR(sampleProbes(g, {5.0f, y, z}).shadow, 0.0f, 1e-6f);
    }
  }
}

TEST(ProbeSampling, InvalidProbesNeverContribute) {
  std::mt19937 rng(5);
  std::vector<ProbeValue> values;
  ProbeGrid a = makeGrid({3, 3, 3}, glm::vec3(0.0f), glm::vec3(1.0f), [&](glm::uvec3 c) {
    ProbeValue v = randomValue(rng);
    v.valid = !(c == glm::uvec3(1, 1, 1) || c == glm::uvec3(2, 0, 1));
    values.push_back(v);
    return v;
  });
  // Same grid, but the invalid probes hold absurd values.
  ProbeGrid b = a;
  for (size_t i : {size_t(1 + 3 * (1 + 3 * 1)), size_t(2 + 3 * (0 + 3 * 1))}) b.probes[i] = encodeProbe(grey(5000.0f, 4000.0f), 0.0f, false);
  std::uniform_real_distribution<float> u(-0.2f, 2.2f);
  for (int k = 0; k < 2000; ++k) {
    const glm::vec3 p(u(rng), u(rng), u(rng));
    const ProbeSample sa = sampleProbes(a, p), sb = sampleProbes(b, p);
    ASSERT_GT(sa.validProbes, 0);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(sa.sh.c[size_t(i)], sb.sh.c[size_t(i)]) << "at " << p.x << "," << p.y << "," << p.z;
    ASSERT_EQ(sa.shadow, sb.shadow);
    // Renormalised: a convex combination of valid L0s stays inside their range.
    ASSERT_LE(luma(sa.sh.c[0]), 10.2f);
  }
  // Exactly on an invalid probe: the valid corners of its cell share equally.
  const ProbeSample on = sampleProbes(b, {1.0f, 1.0f, 1.0f});
  EXPECT_GT(on.validProbes, 0);
  EXPECT_LT(luma(on.sh.c[0]), 10.2f);
}

TEST(ProbeSampling, OutsideTheVolumeIsTheClampedValue) {
  std::mt19937 rng(9);
  ProbeGrid g = makeGrid({3, 2, 4}, {1.0f, 2.0f, 3.0f}, {1.0f, 2.0f, 0.5f}, [&](glm::uvec3) { return randomValue(rng); });
  const glm::vec3 lo(1.0f, 2.0f, 3.0f), hi(3.0f, 4.0f, 4.5f);
  std::uniform_real_distribution<float> u(-5.0f, 10.0f);
  for (int k = 0; k < 500; ++k) {
    const glm::vec3 p(u(rng), u(rng), u(rng));
    expectSame(sampleProbes(g, p), sampleProbes(g, glm::clamp(p, lo, hi)));
  }
  expectSame(sampleProbes(g, {1e30f, -1e30f, 1e30f}), sampleProbes(g, {hi.x, lo.y, hi.z}));
}

TEST(ProbeSampling, OneProbeGridAnswersEverywhere) {
  ProbeValue v;
  v.sh = grey(2.0f, 0.5f);
  v.shadow = 0.0f;
  ProbeGrid g = makeGrid({1, 1, 1}, {4.0f, 5.0f, 6.0f}, glm::vec3(2.0f), [&](glm::uvec3) { return v; });
  for (const glm::vec3 p : {glm::vec3(4, 5, 6), glm::vec3(-100, 3, 7), glm::vec3(4.5f, 5.5f, 6.5f)}) {
    const ProbeSample s = sampleProbes(g, p);
    EXPECT_NEAR(s.sh.c[0].g, 2.0f, 2e-3f);
    EXPECT_NEAR(s.sh.c[1].g, 0.5f, 1e-3f);
    EXPECT_EQ(s.shadow, 0.0f);
    EXPECT_EQ(s.validProbes, 1);
  }
}

TEST(ProbeSampling, FlatGridInterpolatesInItsPlane) {
  // One layer in y; L0 linear in x and z is reproduced exactly by bilinear weights.
  auto l0 = [](float x, float z) { return 1.0f + 0.5f * x + 0.25f * z; };
  ProbeGrid g = makeGrid({3, 1, 4}, {0.0f, 1.0f, 0.0f}, {2.0f, 1.0f, 1.0f}, [&](glm::uvec3 c) {
    ProbeValue v;
    v.sh = grey(l0(2.0f * float(c.x), float(c.z)));
    v.shadow = c.x == 0 ? 1.0f : 0.0f;
    return v;
  });
  for (float x : {0.0f, 0.7f, 1.0f, 2.5f, 4.0f})
    for (float z : {0.0f, 0.3f, 2.5f, 3.0f})
      for (float y : {-3.0f, 1.0f, 9.0f}) {
        const ProbeSample s = sampleProbes(g, {x, y, z});
        EXPECT_NEAR(s.sh.c[0].g, l0(x, z), 2e-3f * l0(x, z));
        EXPECT_NEAR(s.shadow, std::max(0.0f, 1.0f - x / 2.0f), 1e-6f);
      }
}

TEST(ProbeSampling, AllEightInvalidUsesTheFilledNearestValidProbe) {
  // 4 x 2 x 2: the cell between x = 0 and 1 is all invalid; the cooker fills those
  // probes from their nearest valid probe (x = 2), so the lookup there returns it.
  glim::cook::BakedProbeGrid baked;
  baked.layout.counts = {4, 2, 2};
  baked.layout.spacing = glm::vec3(1.0f);
  for (size_t i = 0; i < baked.layout.probeCount(); ++i) {
    const glm::ivec3 c = baked.layout.cell(i);
    baked.sh.push_back(grey(c.x >= 2 ? 3.0f : 100.0f));
    baked.shadow.push_back(c.x >= 2 ? 0.0f : 1.0f);
    baked.valid.push_back(c.x >= 2 ? 1 : 0);
    baked.backFaceShare.push_back(c.x >= 2 ? 0.0f : 1.0f);
  }
  glim::cook::ProbeEncodeStats stats;
  const ProbeGrid g = glim::cook::makeProbeGrid(baked, &stats);
  EXPECT_EQ(stats.filled, 8u);
  for (const glm::vec3 p : {glm::vec3(0.2f, 0.3f, 0.9f), glm::vec3(0.0f), glm::vec3(-4.0f, 0.5f, 0.5f)}) {
    const ProbeSample s = sampleProbes(g, p);
    EXPECT_EQ(s.validProbes, 0);
    EXPECT_NEAR(s.sh.c[0].g, 3.0f, 3e-3f);
    EXPECT_EQ(s.shadow, 0.0f);
  }
  // Half-way into the mixed cell only the valid x = 2 corners count.
  const ProbeSample mixed = sampleProbes(g, {1.5f, 0.5f, 0.5f});
  EXPECT_EQ(mixed.validProbes, 4);
  EXPECT_NEAR(mixed.sh.c[0].g, 3.0f, 3e-3f);
}

TEST(ProbeSampling, NearestValidProbeFill) {
  glim::cook::ProbeGridLayout l;
  l.counts = {5, 1, 1};
  EXPECT_EQ(glim::cook::nearestValidProbe(l, {0, 0, 1, 0, 0}), (std::vector<long>{2, 2, 2, 2, 2}));
  EXPECT_EQ(glim::cook::nearestValidProbe(l, {1, 0, 0, 0, 1}), (std::vector<long>{0, 0, 0, 4, 4}));
  EXPECT_EQ(glim::cook::nearestValidProbe(l, {0, 0, 0, 0, 0}), (std::vector<long>{-1, -1, -1, -1, -1}));
}

TEST(ProbeSampling, NoValidProbeAnywhereIsBlack) {
  glim::cook::BakedProbeGrid baked;
  baked.layout.counts = {2, 2, 1};
  baked.sh.assign(4, grey(7.0f));
  baked.shadow.assign(4, 0.0f);
  baked.valid.assign(4, 0);
  const ProbeGrid g = glim::cook::makeProbeGrid(baked);
  const ProbeSample s = sampleProbes(g, {0.5f, 0.5f, 0.0f});
  EXPECT_EQ(s.validProbes, 0);
  EXPECT_EQ(s.sh.c[0], glm::vec3(0.0f));
  EXPECT_EQ(s.shadow, 0.0f);
}

TEST(ProbeSampling, EmptyOrInconsistentGridIsBlackAndLit) {
  ProbeGrid empty;
  ProbeSample s = sampleProbes(empty, glm::vec3(0.0f));
  EXPECT_EQ(s.sh.c[0], glm::vec3(0.0f));
  EXPECT_EQ(s.shadow, 1.0f);
  ProbeGrid broken = makeGrid({2, 2, 2}, glm::vec3(0.0f), glm::vec3(1.0f), [](glm::uvec3) { return ProbeValue{grey(1.0f)}; });
  broken.probes.pop_back();
  s = sampleProbes(broken, glm::vec3(0.5f));
  EXPECT_EQ(s.sh.c[0], glm::vec3(0.0f));
  EXPECT_EQ(s.shadow, 1.0f);
  EXPECT_EQ(findProbeGrid({broken}, glm::vec3(0.0f)), -1);
  // A NaN position still gives a finite answer.
  ProbeGrid ok = makeGrid({2, 2, 2}, glm::vec3(0.0f), glm::vec3(1.0f), [](glm::uvec3) { return ProbeValue{grey(1.0f)}; });
  s = sampleProbes(ok, glm::vec3(std::nanf(""), 0.5f, 0.5f));
  EXPECT_NEAR(s.sh.c[0].g, 1.0f, 1e-3f);
}

TEST(ProbeSampling, SeveralGridsPickTheContainingThenTheNearest) {
  ProbeGrid a = makeGrid({2, 2, 2}, glm::vec3(0.0f), glm::vec3(1.0f), [](glm::uvec3) { return ProbeValue{grey(1.0f)}; });
  ProbeGrid b = makeGrid({2, 2, 2}, glm::vec3(10.0f), glm::vec3(1.0f), [](glm::uvec3) { return ProbeValue{grey(2.0f)}; });
  const std::vector<ProbeGrid> grids{a, b};
  EXPECT_EQ(findProbeGrid(grids, glm::vec3(0.5f)), 0);
  EXPECT_EQ(findProbeGrid(grids, glm::vec3(10.5f)), 1);
  EXPECT_EQ(findProbeGrid(grids, glm::vec3(3.0f)), 0);
  EXPECT_EQ(findProbeGrid(grids, glm::vec3(8.0f)), 1);
  EXPECT_EQ(findProbeGrid({}, glm::vec3(0.0f)), -1);
  EXPECT_NEAR(sampleProbes(grids, glm::vec3(10.5f)).sh.c[0].g, 2.0f, 2e-3f);
  EXPECT_EQ(sampleProbes(std::vector<ProbeGrid>{}, glm::vec3(0.0f)).shadow, 1.0f);
}

}  // namespace
