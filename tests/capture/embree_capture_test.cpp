// The Embree capture backend against analytic irradiance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "cooker/capture/embree_capture.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace glim::cook;
using glim::math::shIrradiance;
constexpr double kPi = 3.14159265358979323846;

// A quad of half-size `h` at height y, facing +Y (or -Y).
void addQuad(Scene& scene, float h, float y, bool up = true) {
  Primitive p;
  p.positions = {{-h, y, -h}, {h, y, -h}, {h, y, h}, {-h, y, h}};
  p.indices = up ? std::vector<uint32_t>{0, 2, 1, 0, 3, 2} : std::vector<uint32_t>{0, 1, 2, 0, 2, 3};
  Mesh m;
  m.primitives.push_back(p);
  scene.meshes.push_back(m);
  Instance inst;
  inst.mesh = int(scene.meshes.size() - 1);
  scene.instances.push_back(inst);
}

std::vector<CapturePoint> planePoints(int count) {
  std::vector<CapturePoint> pts;
  for (int i = 0; i < count; ++i) pts.push_back({{float(i) * 0.37f - 3.0f, 0.0f, float(i % 7) - 3.0f}, {0, 1, 0}});
  return pts;
}

// Radiance 1 from the sky, 0 from every surface: a capture then measures sky visibility.
RadianceFn uniformSkyOnly() {
  return [](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
  };
}

TEST(EmbreeCapture, UniformSkyOverAnUnoccludedPlaneGivesPiL) {
  Scene scene;
  addQuad(scene, 500.0f, 0.0f);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok()) << capture.message();
  const float L = 1.7f;
  RadianceFn sky = [L](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(L) : glm::vec3(0.0f);
  };
  for (bool jitter : {false, true}) {
    CaptureOptions opt;
    opt.cubeResolution = 32;
    opt.jitter = jitter;
    CaptureResult r = (*capture)->capture(planePoints(20), sky, opt);
    for (const auto& sh : r.sh) EXPECT_NEAR(shIrradiance(sh, {0, 1, 0}).g, kPi * L, 0.005 * kPi * L) << jitter;
    EXPECT_EQ(r.stats.backFaceHits, 0u);
    EXPECT_GT(r.stats.rays, 20u * 3u * 32u * 32u - 1u);
  }
}

TEST(EmbreeCapture, InsideAnEmissiveBoxSeesPiLeAndNoBackFaces) {
  Scene scene;
  glim::test::addClosedBox(scene, glm::vec3(-1.0f), glm::vec3(1.0f), /*inward=*/true);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  const float Le = 0.8f;
  RadianceFn emit = [Le](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Mesh && !h.backFace ? glm::vec3(Le) : glm::vec3(0.0f);
  };
  std::vector<CapturePoint> pts = {{{0, -1, 0}, {0, 1, 0}}, {{0.3f, 0.2f, 1}, {0, 0, -1}}, {{0, 0, 0}, {1, 0, 0}, true}};
  CaptureResult r = (*capture)->capture(pts, emit, {});
  EXPECT_NEAR(shIrradiance(r.sh[0], {0, 1, 0}).r, kPi * Le, 1e-3 * kPi * Le);
  EXPECT_NEAR(shIrradiance(r.sh[1], {0, 0, -1}).r, kPi * Le, 1e-3 * kPi * Le);
  EXPECT_NEAR(r.sh[2].c[0].r, 4.0 * kPi * glim::math::kShY0 * Le, 1e-3);  // full sphere: L0 of a constant
  for (float f : r.backFaceFraction) EXPECT_EQ(f, 0.0f);
}

TEST(EmbreeCapture, PointsInsideSolidGeometrySeeBackFaces) {
  Scene scene;
  glim::test::addClosedBox(scene, glm::vec3(-1.0f), glm::vec3(1.0f), /*inward=*/false);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn black = [](const SurfaceHit&, const glm::vec3&) { return glm::vec3(0.0f); };
  CaptureResult r = (*capture)->capture({{{0, 0, 0}, {0, 1, 0}, true}, {{0, 3, 0}, {0, -1, 0}}}, black, {});
  EXPECT_EQ(r.backFaceFraction[0], 1.0f);
  EXPECT_EQ(r.backFaceFraction[1], 0.0f);
}

TEST(EmbreeCapture, SphereLightGivesTheSolidAngleIrradiance) {
  Scene scene;
  addQuad(scene, 50.0f, 0.0f);
  ShapeLight s;
  s.type = ShapeType::Sphere;
  s.radius = 0.5f;
  s.radiance = glm::vec3(10.0f);
  s.transform[3] = glm::vec4(0, 2, 0, 1);
  scene.shapeLights.push_back(s);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn fn = [&](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::ShapeLight ? scene.shapeLights[size_t(h.shapeLight)].radiance : glm::vec3(0.0f);
  };
  CaptureOptions opt;
  opt.cubeResolution = 64;
  opt.jitter = true;
  CaptureResult r = (*capture)->capture({{{0, 0, 0}, {0, 1, 0}}}, fn, opt);
  // A uniform cap of half-angle a about the normal: exact irradiance L·π·sin²a. Its SH L1
  // projection is L0 = Y0·L·2π(1 − cos a), L1 = Y1·L·π·sin²a, whose irradiance is
  // L·(π/2)·((1 − cos a) + sin²a): L1 keeps only ~3/4 of a small source's irradiance.
  double sinA = 0.5 / 2.0, cosA = std::sqrt(1.0 - sinA * sinA);
  double exact = 10.0 * kPi * sinA * sinA;
  double want = 10.0 * kPi / 2.0 * ((1.0 - cosA) + sinA * sinA);
  EXPECT_NEAR(want / exact, 0.76, 0.01);
  EXPECT_NEAR(shIrradiance(r.sh[0], {0, 1, 0}).r, want, 0.03 * want);
  EXPECT_NEAR(r.sh[0].c[0].r, glim::math::kShY0 * 10.0 * 2.0 * kPi * (1.0 - cosA), 0.03 * r.sh[0].c[0].r);
}

TEST(EmbreeCapture, BitIdenticalWhateverTheThreadCount) {
  Scene scene;
  addQuad(scene, 5.0f, 0.0f);
  addQuad(scene, 2.0f, 1.5f, /*up=*/false);  // a roof
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn fn = [](const SurfaceHit& h, const glm::vec3& d) {
    if (h.kind == SurfaceHit::Kind::Miss) return glm::vec3(1.0f, 0.5f + 0.5f * d.y, 0.2f);
    return glm::vec3(0.1f * h.distance, float(h.triangle), h.barycentric.x);
  };
  CaptureOptions opt;
  opt.cubeResolution = 16;
  opt.jitter = true;
  opt.threads = 1;
  CaptureResult a = (*capture)->capture(planePoints(200), fn, opt);
  opt.threads = 2;
  CaptureResult b = (*capture)->capture(planePoints(200), fn, opt);
  opt.threads = 7;
  CaptureResult c = (*capture)->capture(planePoints(200), fn, opt);
  ASSERT_EQ(a.sh.size(), b.sh.size());
  EXPECT_EQ(std::memcmp(a.sh.data(), b.sh.data(), a.sh.size() * sizeof(a.sh[0])), 0);
  EXPECT_EQ(std::memcmp(a.sh.data(), c.sh.data(), a.sh.size() * sizeof(a.sh[0])), 0);
  // The roof shades the points under it.
  EXPECT_LT(shIrradiance(a.sh[8], {0, 1, 0}).r, kPi * 0.9);
}

TEST(EmbreeCapture, HemisphereSamplerGivesExactlyPiLUnderAnOpenUniformSky) {
  // Importance-sampled for the L1 irradiance kernel: every unoccluded ray adds π·L/M to E.
  Scene scene;
  addQuad(scene, 500.0f, 0.0f);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  const float L = 1.7f;
  RadianceFn sky = [L](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(L) : glm::vec3(0.0f);
  };
  CaptureOptions opt;
  opt.sampler = CaptureSampler::Hemisphere;
  opt.cubeResolution = 8;  // 3·8² = 192 rays
  std::vector<CapturePoint> pts = planePoints(20);
  CaptureResult r = (*capture)->capture(pts, sky, opt);
  EXPECT_EQ(r.stats.rays, 20u * 192u);
  for (size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(shIrradiance(r.sh[i], pts[i].normal).g, kPi * L, 1e-5 * kPi * L) << i;
    // L0 is estimated, not exact: Y0·2π·L within a few per cent at 192 rays.
    EXPECT_NEAR(r.sh[i].c[0].g, glim::math::kShY0 * 2.0 * kPi * L, 0.03 * glim::math::kShY0 * 2.0 * kPi * L) << i;
  }
}

TEST(EmbreeCapture, HemisphereSamplerSpreadsEveryColumnOverPhi) {
  // An upright wall beside a point that looks up hides exactly the half of its hemisphere
  // that faces the wall, whatever the distance: the edge is a meridian, φ = const. Each ray
  // adds exactly 1/M to V = E/π, so V counts the rays that escape. The correlated multi-
  // jittered placement gives the R samples of every column R distinct sub-slots of its φ
  // range, so in each of the two columns the edge crosses, the count is off by at most one
  // ray: |V − ½| ≤ 2/M. Independent jitter in every stratum would miss that bound at most
  // points (its error has a standard deviation of about √(R/3)/M ≈ 3.5/M here).
  const int rows = 36;
  const double m = 3.0 * rows * rows;
  RadianceFn sky = uniformSkyOnly();
  double sumAbs = 0.0;
  int points = 0;
  for (int k = 0; k < 24; ++k) {
    const float a = 0.13f + 0.261f * float(k);  // wall orientations all round
    const glm::vec3 wn(std::cos(a), 0.0f, std::sin(a));
    const glm::vec3 side = glm::cross(wn, glm::vec3(0.0f, 1.0f, 0.0f));
    Scene scene;
    Primitive p;
    const glm::vec3 c = 0.5f * wn;  // 0.5 m away from the points at the origin
    const float h = 2000.0f;
    p.positions = {c - h * side - h * glm::vec3(0, 1, 0), c + h * side - h * glm::vec3(0, 1, 0),
                   c + h * side + h * glm::vec3(0, 1, 0), c - h * side + h * glm::vec3(0, 1, 0)};
    p.indices = {0, 1, 2, 0, 2, 3};
    Mesh mesh;
    mesh.primitives.push_back(p);
    scene.meshes.push_back(mesh);
    Instance inst;
    inst.mesh = 0;
    scene.instances.push_back(inst);
    auto capture = makeEmbreeCapture(scene);
    ASSERT_TRUE(capture.ok());
    std::vector<CapturePoint> pts;
    for (int i = 0; i < 8; ++i) pts.push_back({{0.01f * float(i), 0.0f, -0.01f * float(i)}, {0, 1, 0}});
    CaptureOptions opt;
    opt.sampler = CaptureSampler::Hemisphere;
    opt.cubeResolution = rows;
    opt.occlusionOnly = true;
    opt.seed = uint32_t(17 + k);
    CaptureResult r = (*capture)->capture(pts, sky, opt);
    for (size_t i = 0; i < pts.size(); ++i) {
      const double v = double(shIrradiance(r.sh[i], pts[i].normal).g) / kPi;
      EXPECT_LE(std::abs(v - 0.5), 2.0 / m + 1e-5) << "wall " << k << " point " << i << ": V " << v;
      sumAbs += std::abs(v - 0.5);
      ++points;
    }
  }
  std::printf("phi-aligned edge: mean |V - 1/2| = %.3f / M over %d points\n", sumAbs / points * m, points);
}

TEST(EmbreeCapture, HemisphereSamplerAgreesWithAFineCubeUnderARoof) {
  Scene scene;
  addQuad(scene, 5.0f, 0.0f);
  addQuad(scene, 1.0f, 0.7f, /*up=*/false);  // a roof over the origin
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn fn = [](const SurfaceHit& h, const glm::vec3& d) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f, 0.5f + 0.5f * d.y, 0.2f) : glm::vec3(0.1f);
  };
  std::vector<CapturePoint> pts = {{{0, 0, 0}, {0, 1, 0}}, {{0.8f, 0, 0.3f}, {0, 1, 0}}, {{1.5f, 0, 0}, {0, 1, 0}}};
  // The reference is a jittered cube: the roof's edges are axis-aligned, so they run along
  // the plain cube's texel rows and bias it by O(1/N) (0.3 % at N = 96, measured).
  CaptureOptions cube;
  cube.cubeResolution = 128;
  cube.jitter = true;
  CaptureResult want = (*capture)->capture(pts, fn, cube);
  CaptureOptions hemi;
  hemi.sampler = CaptureSampler::Hemisphere;
  hemi.hemisphereSamples = 3 * 128 * 128;
  hemi.jitter = true;
  CaptureResult got = (*capture)->capture(pts, fn, hemi);
  EXPECT_EQ(got.stats.rays, 3u * 3u * 128u * 128u);
  for (size_t i = 0; i < pts.size(); ++i)
    for (int c = 0; c < 4; ++c)
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(got.sh[i].c[size_t(c)][ch], want.sh[i].c[size_t(c)][ch], 1e-3) << "point " << i << " coefficient " << c;
  EXPECT_LT(shIrradiance(got.sh[0], {0, 1, 0}).r, kPi * 0.5);  // the roof shades the origin
}

TEST(EmbreeCapture, OcclusionOnlyEqualsTheFullTraceWhenHitsAreBlack) {
  Scene scene;
  addQuad(scene, 5.0f, 0.0f);
  addQuad(scene, 2.0f, 1.5f, /*up=*/false);
  glim::test::addClosedBox(scene, glm::vec3(-1.0f), glm::vec3(1.0f), /*inward=*/false);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn fn = [](const SurfaceHit& h, const glm::vec3& d) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f, 0.5f + 0.5f * d.y, 0.2f) : glm::vec3(0.0f);
  };
  for (CaptureSampler sampler : {CaptureSampler::Cube, CaptureSampler::Hemisphere}) {
    CaptureOptions opt;
    opt.cubeResolution = 12;
    opt.jitter = true;
    opt.sampler = sampler;
    CaptureResult full = (*capture)->capture(planePoints(100), fn, opt);
    opt.occlusionOnly = true;
    CaptureResult occ = (*capture)->capture(planePoints(100), fn, opt);
    EXPECT_EQ(full.stats.rays, occ.stats.rays);
    EXPECT_EQ(std::memcmp(full.sh.data(), occ.sh.data(), full.sh.size() * sizeof(full.sh[0])), 0);
  }
}

TEST(EmbreeCapture, HemisphereSamplerIsBitIdenticalWhateverTheThreadCountAndBatch) {
  Scene scene;
  addQuad(scene, 5.0f, 0.0f);
  addQuad(scene, 2.0f, 1.5f, /*up=*/false);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn fn = [](const SurfaceHit& h, const glm::vec3& d) {
    if (h.kind == SurfaceHit::Kind::Miss) return glm::vec3(1.0f, 0.5f + 0.5f * d.y, 0.2f);
    return glm::vec3(0.1f * h.distance, float(h.triangle), h.barycentric.x);
  };
  CaptureOptions opt;
  opt.sampler = CaptureSampler::Hemisphere;
  opt.cubeResolution = 10;
  opt.threads = 1;
  CaptureResult a = (*capture)->capture(planePoints(200), fn, opt);
  opt.threads = 2;
  CaptureResult b = (*capture)->capture(planePoints(200), fn, opt);
  EXPECT_EQ(std::memcmp(a.sh.data(), b.sh.data(), a.sh.size() * sizeof(a.sh[0])), 0);
  // A point captured alone with its sample key gets the same rays as at that index.
  std::vector<CapturePoint> one = {planePoints(200)[137]};
  one[0].sampleKey = 137;
  CaptureResult c = (*capture)->capture(one, fn, opt);
  EXPECT_EQ(std::memcmp(&c.sh[0], &a.sh[137], sizeof(a.sh[0])), 0);
  one[0].sampleKey = 138;
  CaptureResult d = (*capture)->capture(one, fn, opt);
  EXPECT_NE(std::memcmp(&d.sh[0], &a.sh[137], sizeof(a.sh[0])), 0);
}

TEST(EmbreeCapture, AdaptiveRaysUnderAnOpenUniformSkyStopAfterAQuarterAtExactlyPiL) {
  Scene scene;
  addQuad(scene, 500.0f, 0.0f);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  const float L = 1.7f;
  RadianceFn sky = [L](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(L) : glm::vec3(0.0f);
  };
  std::vector<CapturePoint> pts = planePoints(20);
  for (bool occlusionOnly : {false, true}) {
    for (int rows : {8, 7}) {  // 7: blocks of 2 and 1 strata along the odd edges
      CaptureOptions opt;
      opt.sampler = CaptureSampler::Hemisphere;
      opt.cubeResolution = rows;
      opt.occlusionOnly = occlusionOnly;
      opt.adaptiveRays = true;
      opt.adaptiveTolerance = 0.0f;
      CaptureResult r = (*capture)->capture(pts, sky, opt);
      const uint64_t blocks = uint64_t((rows + 1) / 2) * uint64_t((3 * rows + 1) / 2);
      EXPECT_EQ(r.stats.rays, pts.size() * blocks) << rows;
      EXPECT_EQ(r.stats.earlyStops, pts.size());
      for (size_t i = 0; i < pts.size(); ++i) {
        EXPECT_EQ(r.stoppedEarly[i], 1);
        EXPECT_NEAR(shIrradiance(r.sh[i], pts[i].normal).g, kPi * L, 1e-5 * kPi * L) << i;
        EXPECT_NEAR(r.sh[i].c[0].g, glim::math::kShY0 * 2.0 * kPi * L, 0.06 * glim::math::kShY0 * 2.0 * kPi * L) << i;
      }
    }
  }
}

TEST(EmbreeCapture, AdaptiveRaysThatGoOnAreTheFullEstimatorBitForBit) {
  // A sky that varies with direction: no first batch is unanimous at tolerance 0, so every
  // point traces all its strata and must give exactly the capture without the option.
  Scene scene;
  addQuad(scene, 5.0f, 0.0f);
  addQuad(scene, 2.0f, 1.5f, /*up=*/false);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn fn = [](const SurfaceHit& h, const glm::vec3& d) {
    if (h.kind == SurfaceHit::Kind::Miss) return glm::vec3(1.0f, 0.5f + 0.5f * d.y, 0.2f);
    return glm::vec3(0.1f * h.distance, float(h.triangle), h.barycentric.x);
  };
  for (bool occlusionOnly : {false, true}) {
    for (int rows : {10, 9}) {
      CaptureOptions opt;
      opt.sampler = CaptureSampler::Hemisphere;
      opt.cubeResolution = rows;
      opt.occlusionOnly = occlusionOnly;
      CaptureResult full = (*capture)->capture(planePoints(100), fn, opt);
      opt.adaptiveRays = true;
      opt.adaptiveTolerance = 0.0f;
      CaptureResult adaptive = (*capture)->capture(planePoints(100), fn, opt);
      EXPECT_EQ(adaptive.stats.earlyStops, 0u);
      EXPECT_EQ(adaptive.stats.rays, full.stats.rays);
      EXPECT_EQ(std::memcmp(full.sh.data(), adaptive.sh.data(), full.sh.size() * sizeof(full.sh[0])), 0);
    }
  }
}

TEST(EmbreeCapture, AdaptiveRaysUnderARoofStayNearTheFullEstimator) {
  // Points from under a roof to open ground: in between, first batches see both the roof and
  // the sky and go on; those that stop where the roof is small in their view are biased by
  // what their quarter missed. Measured at 300 rays (75 in the first batch): 180 of 400 stop,
  // mean |ΔE| / π 0.0012, max 0.023 (a far point whose quarter missed the roof).
  Scene scene;
  addQuad(scene, 50.0f, 0.0f);
  addQuad(scene, 1.0f, 0.7f, /*up=*/false);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn sky = uniformSkyOnly();
  std::vector<CapturePoint> pts;
  for (int i = 0; i < 400; ++i) pts.push_back({{float(i) * 0.02f - 0.5f, 0.0f, float(i % 9) * 0.1f - 0.4f}, {0, 1, 0}});
  CaptureOptions opt;
  opt.sampler = CaptureSampler::Hemisphere;
  opt.cubeResolution = 10;
  opt.occlusionOnly = true;
  CaptureResult full = (*capture)->capture(pts, sky, opt);
  opt.adaptiveRays = true;
  CaptureResult adaptive = (*capture)->capture(pts, sky, opt);
  EXPECT_GT(adaptive.stats.earlyStops, 40u) << "the far points see open sky";
  EXPECT_LT(adaptive.stats.earlyStops, 360u) << "the points under and near the roof go on";
  EXPECT_LT(adaptive.stats.rays, full.stats.rays);
  double sumAbs = 0.0, worst = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double d = std::abs(double(shIrradiance(adaptive.sh[i], {0, 1, 0}).g - shIrradiance(full.sh[i], {0, 1, 0}).g)) / kPi;
    if (!adaptive.stoppedEarly[i]) {
      EXPECT_EQ(std::memcmp(&adaptive.sh[i], &full.sh[i], sizeof(full.sh[i])), 0) << i;
    }
    sumAbs += d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(sumAbs / double(pts.size()), 0.003);
  EXPECT_LT(worst, 0.05);
  std::printf("adaptive rays under a roof: %llu of %zu stopped early, mean |dV| %.6f, max %.5f\n",
              static_cast<unsigned long long>(adaptive.stats.earlyStops), pts.size(), sumAbs / double(pts.size()), worst);
}

TEST(EmbreeCapture, AdaptiveRaysAreBitIdenticalWhateverTheThreadCount) {
  Scene scene;
  addQuad(scene, 5.0f, 0.0f);
  addQuad(scene, 2.0f, 1.5f, /*up=*/false);
  auto capture = makeEmbreeCapture(scene);
  ASSERT_TRUE(capture.ok());
  RadianceFn sky = uniformSkyOnly();
  CaptureOptions opt;
  opt.sampler = CaptureSampler::Hemisphere;
  opt.cubeResolution = 9;
  opt.adaptiveRays = true;
  opt.threads = 1;
  CaptureResult a = (*capture)->capture(planePoints(300), sky, opt);
  opt.threads = 2;
  CaptureResult b = (*capture)->capture(planePoints(300), sky, opt);
  EXPECT_GT(a.stats.earlyStops, 0u);
  EXPECT_LT(a.stats.earlyStops, 300u);
  EXPECT_EQ(a.stats.earlyStops, b.stats.earlyStops);
  EXPECT_EQ(a.stats.rays, b.stats.rays);
  EXPECT_EQ(std::memcmp(a.sh.data(), b.sh.data(), a.sh.size() * sizeof(a.sh[0])), 0);
}

// Turned cubes (CaptureOptions::cubeFrame, cube_sh.h) under an open sky whose radiance is linear in
// the direction, L(d) = c + a·d, at points with tilted normals. The L1 projection of the light above
// a normal n has a closed form: ∫_H Y0·L dω = Y0(2πc + π a·n), ∫_H d·L dω = π c n + (2π/3) a (the
// hemisphere holds half of ∫ d dᵀ dω = (4π/3) I). A cube turned to the normal has its horizon on
// texel edges and keeps exactly 3N² texels; the world's cube cuts the horizon through texels, which
// it counts whole or not at all, so its error is first order in the texel size. What is left on
// the turned cube is the midpoint rule at a kink along the texel grid (cube_sh.h: (h²/24)·jump,
// ≈ 3e-4 of the DC at N = 32). Measured: world 1.3e-2, normal and twisted 3.7e-4.
TEST(EmbreeCapture, TurnedCubesFollowTheHorizonExactly) {
  Scene empty;
  auto cap = makeEmbreeCapture(empty);
  ASSERT_TRUE(cap.ok()) << cap.message();
  const float c = 1.0f;
  const glm::vec3 a(0.3f, -0.2f, 0.5f);
  const RadianceFn sky = [&](const SurfaceHit& h, const glm::vec3& d) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(c + glm::dot(a, d)) : glm::vec3(0.0f);
  };
  std::vector<CapturePoint> pts;
  for (int i = 0; i < 12; ++i) {
    const float t = float(i) * 0.61f;
    pts.push_back({{0, 0, 0}, glm::normalize(glm::vec3(std::cos(t), 0.4f + 0.3f * std::sin(1.7f * t), std::sin(t)))});
  }
  pts.push_back({{0, 0, 0}, {0, 0, -1}});  // n.z < 0: the other branch of the basis
  pts.push_back({{0, 0, 0}, {0, 1, 0}});
  const int n = 32;
  double worst[3] = {0, 0, 0};
  for (int fi = 0; fi < 3; ++fi) {
    CaptureOptions o;
    o.cubeResolution = n;
    o.threads = 2;
    o.cubeFrame = fi == 0 ? CubeFrame::World : fi == 1 ? CubeFrame::Normal : CubeFrame::Twisted;
    const CaptureResult r = (*cap)->capture(pts, sky, o);
    for (size_t i = 0; i < pts.size(); ++i) {
      const glm::dvec3 nn(pts[i].normal), aa(a);
      const double dc = glim::math::kShY0 * (2.0 * kPi * c + kPi * glm::dot(aa, nn));
      const glm::dvec3 lin = glim::math::kShY1 * (kPi * c * nn + (2.0 * kPi / 3.0) * aa);
      const double got[4] = {r.sh[i].c[0].x, r.sh[i].c[1].x, r.sh[i].c[2].x, r.sh[i].c[3].x};
      const double want[4] = {dc, lin.y, lin.z, lin.x};
      for (int k = 0; k < 4; ++k) worst[fi] = std::max(worst[fi], std::abs(got[k] - want[k]) / dc);
    }
    if (fi > 0) {
      EXPECT_EQ(r.stats.rays, uint64_t(pts.size()) * uint64_t(3 * n * n)) << "3N² texels per point";
    }
  }
  std::printf("linear sky, N = %d, largest SH error / DC: world %.2e, normal %.2e, twisted %.2e\n", n, worst[0], worst[1],
              worst[2]);
  EXPECT_LE(worst[1], 5e-4);
  EXPECT_LE(worst[2], 5e-4);
  EXPECT_GT(worst[0], 5.0 * worst[1]) << "the world's cube cuts the horizon through texels";
}

// A twisted cube is seeded per point: the same result whatever the thread count or batch, and a
// different pattern from the untwisted one under a roof (the same light, other directions).
TEST(EmbreeCapture, TwistedCubesAreBitIdenticalWhateverTheThreadCountAndBatch) {
  Scene s;
  addQuad(s, 0.5f, 1.0f, /*up=*/false);
  auto cap = makeEmbreeCapture(s);
  ASSERT_TRUE(cap.ok()) << cap.message();
  std::vector<CapturePoint> pts = planePoints(23);
  for (size_t i = 0; i < pts.size(); ++i) pts[i].sampleKey = 1000 + i;
  CaptureOptions o;
  o.cubeResolution = 12;
  o.cubeFrame = CubeFrame::Twisted;
  o.threads = 1;
  const CaptureResult one = (*cap)->capture(pts, uniformSkyOnly(), o);
  o.threads = 2;
  const CaptureResult two = (*cap)->capture(pts, uniformSkyOnly(), o);
  const std::vector<CapturePoint> tail(pts.begin() + 5, pts.end());
  const CaptureResult part = (*cap)->capture(tail, uniformSkyOnly(), o);
  ASSERT_EQ(std::memcmp(one.sh.data(), two.sh.data(), one.sh.size() * sizeof(one.sh[0])), 0);
  ASSERT_EQ(std::memcmp(part.sh.data(), one.sh.data() + 5, part.sh.size() * sizeof(part.sh[0])), 0);
  o.cubeFrame = CubeFrame::Normal;
  const CaptureResult plain = (*cap)->capture(pts, uniformSkyOnly(), o);
  EXPECT_NE(std::memcmp(plain.sh.data(), one.sh.data(), one.sh.size() * sizeof(one.sh[0])), 0);
}

}  // namespace
