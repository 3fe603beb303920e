// Seamless charts (docs/bake.md "Seams"): seam edges found by position and UV and left alone
// across hard edges; the least-squares stitch makes the two sides of a cylinder's seam decode
// to the same irradiance (≤ 1/255 of the range; more before); nothing else moves; a scene
// without seams bakes the same bytes with the stitch on or off; threads do not change bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/support/scene_builders.h"
#include "cooker/atlas/atlas.h"
#include "cooker/bake/bake_level.h"
#include "cooker/pack/encode_level.h"
#include "cooker/plan/option_table.h"
#include "cooker/seams/seam_discontinuity.h"
#include "cooker/seams/seam_edges.h"
#include "cooker/seams/seam_samples.h"
#include "cooker/seams/seam_stitch.h"
#include "cooker/texels/texels.h"
#include "cooker/unwrap/unwrap.h"

namespace {

using namespace glim;
using namespace glim::cook;

constexpr float kPi = 3.14159265358979f;

// An open cylinder of radius r and height h around +y, smooth radial normals, `segments`
// around and `rows` up. With `uv1`, TEXCOORD_1 unrolls it: u = angle / 2π (the seam is the
// cut at angle 0 = +x, where u = 0 meets u = 1), v = height / circumference (texels square).
Mesh cylinderMesh(int segments, int rows, float r, float h, bool uv1) {
  Primitive p;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= segments; ++i) {
      const float a = 2.0f * kPi * float(i % segments) / float(segments);
      const glm::vec3 n(std::cos(a), 0.0f, std::sin(a));
      p.positions.push_back(glm::vec3(r * n.x, h * float(j) / float(rows), r * n.z));
      p.normals.push_back(n);
      if (uv1) p.uv1.push_back({float(i) / float(segments), h * float(j) / float(rows) / (2.0f * kPi * r)});
    }
  const auto at = [&](int i, int j) { return uint32_t(j * (segments + 1) + i); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      // Outward: the winding whose normal points away from the axis.
      const glm::vec3 n = glm::cross(p.positions[b] - p.positions[a], p.positions[c] - p.positions[a]);
      if (glm::dot(n, p.normals[a] + p.normals[b]) > 0.0f) p.indices.insert(p.indices.end(), {a, b, c, a, c, d});
      else p.indices.insert(p.indices.end(), {a, c, b, a, d, c});
    }
  Mesh m;
  m.name = "cylinder";
  m.primitives.push_back(p);
  return m;
}

// The cylinder under a blue-white sky with a warm lamp beside it, just off the seam, so that
// the light changes fast across the seam (and the bake's noise differs on either side).
Scene cylinderScene(bool handUv) {
  Scene s;
  const int grey = test::addMaterial(s, glm::vec3(0.7f));
  const int lamp = test::addMaterial(s, glm::vec3(0.5f), glm::vec3(6.0f, 4.0f, 2.0f));
  Mesh cyl = cylinderMesh(32, 4, 0.5f, 1.0f, handUv);
  cyl.primitives[0].material = grey;
  if (!handUv) {
    UnwrapOptions uo;
    uo.texelsPerUnit = 8.0;
    uo.threads = 1;
    auto st = unwrapMesh(cyl, uo, "cylinder");
    EXPECT_TRUE(st.ok()) << st.message();
  }
  s.meshes.push_back(cyl);
  Instance inst;
  inst.name = "cylinder";
  inst.mesh = 0;
  inst.lightmapped = true;
  s.instances.push_back(inst);
  test::addBox(s, {0.75f, 0.3f, 0.1f}, {0.95f, 0.7f, 0.4f}, false, lamp);
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(0.3f, 0.4f, 0.6f);
  return s;
}

BakeOptions cylinderOptions(bool stitch) {
  BakeOptions o;
  o.cubeResolution = 8;
  o.bounces = 1;
  o.texelsPerMeter = 8.0f;
  o.seamStitch = stitch;
  return o;
}

struct SeamBake {
  format::Level level;
  BakeReport report;
  BakeDetail detail;
  SeamSamples seams;
  SeamDiscontinuity gap;
};

SeamBake bakeAndMeasure(const Scene& s, const BakeOptions& o) {
  SeamBake b;
  auto level = bakeLevel(s, o, b.report, &b.detail);
  EXPECT_TRUE(level.ok()) << level.message();
  if (!level.ok()) return b;
  b.level = std::move(*level);
  b.seams = sampleSeams(s, b.detail.atlas);
  const glm::vec3 range = decodedIrradianceRange(b.level.lightmapPages, b.level.meta.lumaMax, b.detail.texels);
  b.gap = measureSeamDiscontinuity(b.seams, b.level.lightmapPages, b.level.meta.lumaMax, range, b.detail.lighting.valid);
  return b;
}

// Every texel some seam pair reads, per page.
std::vector<std::vector<uint8_t>> footprintTexels(const SeamSamples& seams, const std::vector<format::LightmapPage>& pages) {
  std::vector<std::vector<uint8_t>> in(pages.size());
  for (size_t pg = 0; pg < pages.size(); ++pg) in[pg].assign(size_t(pages[pg].width) * pages[pg].height, 0);
  for (const SeamSample& s : seams.samples)
    for (const TexelFootprint& f : s.side)
      for (int k = 0; k < f.count; ++k) in[size_t(s.page)][f.texel[size_t(k)]] = 1;
  return in;
}

TEST(SeamEdges, CylinderCutIsOneSeamEdgePerRow) {
  const MeshSeams m = findMeshSeams(cylinderMesh(32, 4, 0.5f, 1.0f, true));
  ASSERT_EQ(m.edges.size(), 4u);
  EXPECT_EQ(m.creases, 0u);
  for (const SeamEdge& e : m.edges) {
    EXPECT_NEAR(e.position[0].z, 0.0f, 1e-6f) << "the cut at angle 0";
    for (int end = 0; end < 2; ++end)
      EXPECT_NEAR(std::fabs(e.side[0].uv[end].x - e.side[1].uv[end].x), 1.0f, 1e-6f) << "u = 0 meets u = 1";
  }
}

TEST(SeamEdges, WeldsPositionsWithinATolerance) {
  Mesh m = cylinderMesh(32, 4, 0.5f, 1.0f, true);
  // Move the u = 1 copies of the seam vertices by 1e-7 of the size: still one point each.
  for (int j = 0; j <= 4; ++j) m.primitives[0].positions[size_t(j * 33 + 32)].x += 1e-7f;
  EXPECT_EQ(findMeshSeams(m).edges.size(), 4u);
  // 1e-3 of the size apart is a gap, not a seam.
  for (int j = 0; j <= 4; ++j) m.primitives[0].positions[size_t(j * 33 + 32)].x += 1e-3f;
  EXPECT_EQ(findMeshSeams(m).edges.size(), 0u);
}

TEST(SeamEdges, HardEdgesAreCreasesNotSeams) {
  // A box of one chart per face: its 12 edges are UV seams. With flat normals they are creases.
  Scene s;
  test::addBox(s, {0, 0, 0}, {1, 1, 1}, false, -1);
  const MeshSeams flat = findMeshSeams(s.meshes[0]);
  EXPECT_EQ(flat.edges.size(), 0u);
  EXPECT_EQ(flat.creases, 12u);
  // The same box with the corners' normals averaged (one smooth surface): 12 seams to stitch.
  Mesh smooth = s.meshes[0];
  Primitive& p = smooth.primitives[0];
  for (size_t i = 0; i < p.positions.size(); ++i) p.normals[i] = glm::normalize(p.positions[i] - glm::vec3(0.5f));
  const MeshSeams round = findMeshSeams(smooth);
  EXPECT_EQ(round.edges.size(), 12u);
  EXPECT_EQ(round.creases, 0u);
}

TEST(SeamSamples, BilinearFootprintIsTheGpuFilter) {
  // Half-way between the centres of texels (3, 5) and (4, 5), a quarter down to row 6.
  const TexelFootprint f = bilinearFootprint({4.0, 5.75}, 16);
  ASSERT_EQ(f.count, 4);
  const float expected[4] = {0.375f, 0.375f, 0.125f, 0.125f};
  const uint32_t texel[4] = {5 * 16 + 3, 5 * 16 + 4, 6 * 16 + 3, 6 * 16 + 4};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(f.texel[size_t(k)], texel[k]);
    EXPECT_NEAR(f.weight[size_t(k)], expected[k], 1e-6f);
  }
  // On a texel centre, one tap; at the page's corner, clamped taps fold onto one texel.
  EXPECT_EQ(bilinearFootprint({2.5, 7.5}, 16).count, 1);
  const TexelFootprint corner = bilinearFootprint({0.1, 0.1}, 16);
  ASSERT_EQ(corner.count, 1);
  EXPECT_EQ(corner.texel[0], 0u);
  EXPECT_NEAR(corner.weight[0], 1.0f, 1e-6f);
}

TEST(SeamSamples, PairsReadTheSameSurfacePointOnBothSides) {
  // The unwrapped cylinder's charts are turned and packed apart: each pair's two lookups of
  // the texels' positions (where both read surface texels only) land on one point.
  {
    const Scene s = cylinderScene(false);
    AtlasOptions ao;
    ao.texelsPerMeter = 8.0f;
    auto atlas = packAtlas(s, ao);
    ASSERT_TRUE(atlas.ok()) << atlas.message();
    const TexelSet texels = rasterizeTexels(s, *atlas);
    const SeamSamples seams = sampleSeams(s, *atlas);
    ASSERT_FALSE(seams.samples.empty());
    size_t measured = 0;
    for (const SeamSample& sm : seams.samples) {
      glm::dvec3 at[2];
      bool surface = true;
      for (int side = 0; side < 2; ++side) {
        at[side] = glm::dvec3(0.0);
        for (int k = 0; k < sm.side[side].count; ++k) {
          const LightmapTexel& t = texels.pages[size_t(sm.page)].texels[sm.side[side].texel[size_t(k)]];
          surface &= t.valid();
          at[side] += double(sm.side[side].weight[size_t(k)]) * glm::dvec3(t.position);
        }
      }
      if (!surface) continue;
      ++measured;
      EXPECT_LT(glm::length(at[0] - at[1]) * 8.0, 0.75) << "texels apart";
      EXPECT_GT(double(glm::dot(glm::normalize(glm::vec3(at[0].x, 0.0, at[0].z)), sm.normal)), 0.95);
    }
    EXPECT_GT(measured, 5u);
  }
}

TEST(SeamStitch, MakesPairsAgreeAndMovesOnlyTheirTexels) {
  // One 8×8 page, a constant field with two unrelated values at the two "sides" of a seam.
  LightmapLighting lighting;
  lighting.pageSize = 8;
  lighting.sh.assign(1, std::vector<math::Sh1Rgb>(64));
  lighting.valid.assign(1, std::vector<uint8_t>(64, 1));
  for (size_t i = 0; i < 64; ++i) lighting.sh[0][i].c[0] = glm::vec3(1.0f + 0.1f * float(i));
  SeamSamples seams;
  for (int k = 0; k < 12; ++k) {  // side A along column 1-2, side B along column 5-6
    SeamSample s;
    const double y = 1.0 + 0.5 * k;
    s.side[0] = bilinearFootprint({2.0, y}, 8);
    s.side[1] = bilinearFootprint({6.0, y}, 8);
    s.normal = {0, 1, 0};
    seams.samples.push_back(s);
  }
  const std::vector<math::Sh1Rgb> baked = lighting.sh[0];
  StitchedTexels original;
  const SeamSystems systems = buildSeamSystems(seams, lighting.valid);
  stitchLightmapSeams(lighting, systems, &original);
  EXPECT_EQ(systems.pairs, 12u);
  ASSERT_EQ(original.size(), 1u);
  EXPECT_EQ(original[0].size(), systems.texels);
  auto lookupIn = [](const std::vector<math::Sh1Rgb>& sh, const TexelFootprint& f) {
    double v = 0.0;
    for (int k = 0; k < f.count; ++k) v += f.weight[size_t(k)] * sh[f.texel[size_t(k)]].c[0].r;
    return v;
  };
  auto lookup = [&](const TexelFootprint& f) { return lookupIn(lighting.sh[0], f); };
  for (const SeamSample& s : seams.samples) {
    EXPECT_GT(std::fabs(lookupIn(baked, s.side[0]) - lookupIn(baked, s.side[1])), 0.3) << "as baked, 0.4 apart";
    EXPECT_NEAR(lookup(s.side[0]), lookup(s.side[1]), 1e-3) << "stitched";
  }
  const std::vector<std::vector<uint8_t>> in = [&] {
    std::vector<std::vector<uint8_t>> v(1, std::vector<uint8_t>(64, 0));
    for (const SeamSample& s : seams.samples)
      for (const TexelFootprint& f : s.side)
        for (int k = 0; k < f.count; ++k) v[0][f.texel[size_t(k)]] = 1;
    return v;
  }();
  for (size_t i = 0; i < 64; ++i) {
    if (!in[0][i]) {
      EXPECT_EQ(lighting.sh[0][i].c[0], baked[i].c[0]) << "texel " << i << " is read by no pair";
    }
    EXPECT_EQ(lighting.sh[0][i].c[1], glm::vec3(0.0f)) << "a channel that agreed stays";
  }
  // A texel without lighting in a footprint: the pair is left alone, and its texels with it.
  lighting.sh[0] = baked;
  lighting.valid[0][size_t(1 * 8 + 1)] = 0;
  const SeamSystems skipped = buildSeamSystems(seams, lighting.valid);
  EXPECT_GT(skipped.skippedPairs, 0u);
  EXPECT_EQ(skipped.pairs + skipped.skippedPairs, 12u);
}

TEST(SeamStitch, CylinderSeamDecodesToTheSameIrradianceOnBothSides) {
  const Scene s = cylinderScene(true);
  const SeamBake off = bakeAndMeasure(s, cylinderOptions(false));
  const SeamBake on = bakeAndMeasure(s, cylinderOptions(true));
  ASSERT_EQ(off.seams.edges, 4u);
  ASSERT_GE(off.gap.pairs, 24u) << "3 per texel along 8 texels";
  EXPECT_EQ(on.gap.pairs, off.gap.pairs) << "every pair reads lit texels";
  std::printf("cylinder (hand UV1): gap max %.5f mean %.5f before, max %.5f mean %.5f after (1/255 = %.5f); "
              "at 45° normals max %.5f before, %.5f after; report: %zu texels stitched, largest change %.4f, %zu code moves\n",
              off.gap.max, off.gap.mean, on.gap.max, on.gap.mean, 1.0 / 255.0, off.gap.maxTilted, on.gap.maxTilted,
              on.report.seams.texels, on.report.seams.maxTexelChange, on.report.seams.codeMoves);
  EXPECT_GT(off.gap.max, 1.0 / 255.0) << "the bake alone leaves a visible seam";
  EXPECT_LE(on.gap.max, 1.0 / 255.0);
  EXPECT_LE(on.gap.maxTilted, 1.0 / 255.0) << "the direction agrees too (normal-mapped shading)";
  EXPECT_LT(on.gap.mean, off.gap.mean);
  // The bake's own measure agrees with this one.
  EXPECT_TRUE(on.report.seams.stitched);
  EXPECT_FALSE(off.report.seams.stitched);
  EXPECT_NEAR(on.report.seams.after.max, on.gap.max, 1e-6);
  EXPECT_NEAR(on.report.seams.before.max, off.gap.max, 1e-6) << "before = the stitch-off bake's seam";
  // Only the texels the pairs read move: the luma range and every other texel's bytes stay.
  EXPECT_EQ(on.level.meta.lumaMax, off.level.meta.lumaMax);
  const auto in = footprintTexels(on.seams, on.level.lightmapPages);
  ASSERT_EQ(on.level.lightmapPages.size(), off.level.lightmapPages.size());
  size_t moved = 0, elsewhere = 0;
  for (size_t pg = 0; pg < in.size(); ++pg) {
    const auto &a = on.level.lightmapPages[pg], &b = off.level.lightmapPages[pg];
    for (size_t i = 0; i < in[pg].size(); ++i) {
      bool same = true;
      for (size_t c = 0; c < 4; ++c) same &= a.image0[i * 4 + c] == b.image0[i * 4 + c] && a.image1[i * 4 + c] == b.image1[i * 4 + c];
      if (in[pg][i]) moved += !same;
      else elsewhere += !same;
    }
  }
  EXPECT_EQ(elsewhere, 0u) << "texels away from the seam are bit for bit as baked";
  EXPECT_GT(moved, 0u);
}

TEST(SeamStitch, UnwrappedCylinderSeamsAgreeToo) {
  // cooker/unwrap cuts the tube into several charts, turned and packed: seams between charts.
  const Scene s = cylinderScene(false);
  const SeamBake off = bakeAndMeasure(s, cylinderOptions(false));
  const SeamBake on = bakeAndMeasure(s, cylinderOptions(true));
  ASSERT_GE(off.seams.edges, 8u) << "at least two cuts of four rows";
  std::printf("cylinder (unwrapped, %zu seam edges): gap max %.5f mean %.5f before, max %.5f mean %.5f after; "
              "at 45° normals max %.5f before, %.5f after\n",
              off.seams.edges, off.gap.max, off.gap.mean, on.gap.max, on.gap.mean, off.gap.maxTilted, on.gap.maxTilted);
  EXPECT_EQ(on.gap.pairs, off.gap.pairs);
  EXPECT_GT(off.gap.max, 1.0 / 255.0);
  EXPECT_LE(on.gap.max, 1.0 / 255.0);
  EXPECT_LE(on.gap.maxTilted, 1.0 / 255.0);
}

TEST(SeamStitch, HardEdgedBoxIsNotSmearedAndBakesTheSameBytes) {
  // The courtyard's boxes: one chart per face, flat normals — every UV seam is a crease.
  Scene s;
  const int grey = test::addMaterial(s, glm::vec3(0.6f));
  const int lamp = test::addMaterial(s, glm::vec3(0.6f), glm::vec3(4.0f));
  test::addGround(s, 3.0f, grey);
  test::addBox(s, {-1, 0, -1}, {1, 2, 1}, false, grey);
  test::addBox(s, {1.5f, 0, 1.5f}, {2, 0.5f, 2}, false, lamp);
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(0.5f);
  BakeOptions o = cylinderOptions(true);
  o.texelsPerMeter = 4.0f;
  auto plan = planBake(s, o);
  ASSERT_TRUE(plan.ok()) << plan.message();
  EXPECT_FALSE(plan->seams.on);
  EXPECT_EQ(plan->seams.edges, 0u);
  EXPECT_EQ(plan->seams.creases, 24u);
  EXPECT_NE(plan->seams.reason.find("no seams"), std::string::npos) << plan->seams.reason;
  EXPECT_NE(plan->seams.reason.find("24 seams on hard edges are left alone"), std::string::npos) << plan->seams.reason;
  EXPECT_EQ(plan->json().find("seamStitch"), std::string::npos) << "no seams: the plan keeps its bytes";
  BakeReport ra, rb;
  auto a = bakeLevel(s, o, ra);
  o.seamStitch = false;
  auto b = bakeLevel(s, o, rb);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(ra.seams.stitched);
  auto ea = pack::encodeLevel(*a), eb = pack::encodeLevel(*b);
  ASSERT_TRUE(ea.ok() && eb.ok());
  EXPECT_EQ(*ea, *eb) << "nothing to stitch: the same file, byte for byte";
}

TEST(SeamStitch, PlanSaysHowManySeamsAndTheOptionTurnsItOff) {
  const Scene s = cylinderScene(true);
  auto on = planBake(s, cylinderOptions(true));
  ASSERT_TRUE(on.ok()) << on.message();
  EXPECT_TRUE(on->seams.on);
  EXPECT_NE(on->seams.reason.find("4 seam edges in 1 lightmapped instance"), std::string::npos) << on->seams.reason;
  bool listed = false;
  for (const std::string& l : on->lines()) listed |= l.rfind("seam-stitch: on - 4 seam edges", 0) == 0;
  EXPECT_TRUE(listed);
  EXPECT_NE(on->json(0).find("\"seamStitch\":{\"on\":true,\"forced\":false,\"edges\":4"), std::string::npos) << on->json(0);

  BakeOptions o;
  const BakeOptionSpec* spec = findBakeOption("--seam-stitch");
  ASSERT_NE(spec, nullptr);
  ASSERT_TRUE(applyBakeOption(o, *spec, "off").ok());
  EXPECT_FALSE(o.seamStitch);
  const Status bad = applyBakeOption(o, *spec, "maybe");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.message(), "--seam-stitch must be on or off, got 'maybe'");
  o = cylinderOptions(false);
  auto off = planBake(s, o);
  ASSERT_TRUE(off.ok());
  EXPECT_FALSE(off->seams.on);
  EXPECT_TRUE(off->seams.forced);
  EXPECT_NE(off->seams.reason.find("--seam-stitch off"), std::string::npos);
  EXPECT_NE(bakeOptionsHelp().find("--seam-stitch on|off"), std::string::npos);
}

TEST(SeamStitch, BytesAreIdenticalForOneAndTwoThreads) {
  const Scene s = cylinderScene(false);
  BakeOptions o = cylinderOptions(true);
  o.threads = 1;
  BakeReport r1, r2;
  auto a = bakeLevel(s, o, r1);
  o.threads = 2;
  auto b = bakeLevel(s, o, r2);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(r1.seams.stitched);
  EXPECT_GT(r1.seams.codeMoves + r1.seams.texels, 0u);
  auto ea = pack::encodeLevel(*a), eb = pack::encodeLevel(*b);
  ASSERT_TRUE(ea.ok() && eb.ok());
  EXPECT_EQ(*ea, *eb) << "the whole file, byte for byte";
}

}  // namespace
