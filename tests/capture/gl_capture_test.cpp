// The GL raster capture (cooker/capture/gl_capture.h) against closed forms and against the Embree
// capture. Skips where no GL 3.3 core context can be made.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "cooker/capture/cube_sh.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/capture/gl_capture.h"
#include "cooker/import/import.h"
#include "cooker/radiosity/sky.h"
#include "tests/support/scene_builders.h"

namespace {

using namespace glim::cook;
using glim::math::shIrradiance;
constexpr double kPi = 3.14159265358979323846;

#define GL_CAPTURE_OR_SKIP(var, scene)                                          \
  auto var##_made = GlCapture::create(scene);                                   \
  if (!var##_made) GTEST_SKIP() << var##_made.message();                        \
  GlCapture& var = **var##_made

// The gazebo (../shared/assets) as `scene`, and `gl` capturing it under a unit sky with black
// geometry; skips where ../shared or a GL 3.3 core context is absent.
#define GAZEBO_UNDER_A_UNIT_SKY_OR_SKIP(scene, gl)                                                   \
  const std::string scene##_path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";                    \
  if (!std::filesystem::exists(scene##_path)) GTEST_SKIP() << "no " << scene##_path << " (../shared absent)"; \
  auto scene = importScene(scene##_path);                                                            \
  ASSERT_TRUE(scene.ok()) << scene.message();                                                        \
  GL_CAPTURE_OR_SKIP(gl, *scene);                                                                    \
  GlRadianceScene scene##_sky;                                                                       \
  scene##_sky.sky = glm::vec3(1.0f);                                                                 \
  ASSERT_TRUE(gl.setRadiance(scene##_sky).ok())

double irradiance(const CaptureResult& r, size_t i, const glm::vec3& n, int channel = 0) {
  return double(shIrradiance(r.sh[i].channel(channel), n));
}

// A closed room whose inner walls all send Le: whatever a point inside sees, E = π·Le.
TEST(GlCapture, WhiteFurnaceEmissiveWalls) {
  Scene s;
  const glm::vec3 le(0.5f, 1.0f, 2.0f);
  const int mat = glim::test::addMaterial(s, glm::vec3(0.0f), le);
  glim::test::addBox(s, {-1, 0, -1}, {1, 2, 1}, /*inward=*/true, mat);
  GL_CAPTURE_OR_SKIP(gl, s);
  GlRadianceScene field;
  field.emissiveFromScene(s);
  field.sky = glm::vec3(100.0f);  // must not leak in: the room is closed
  ASSERT_TRUE(gl.setRadiance(field).ok());
  const std::vector<CapturePoint> pts = {
      {{0, 1, 0}, {0, 1, 0}},                           // the centre, facing up
      {{0, 0, 0}, {0, 1, 0}},                           // on the floor
      {{0.3f, 1.7f, -0.2f}, glm::normalize(glm::vec3(1, -1, 0.5f))},
      {{-1, 1, 0.4f}, {1, 0, 0}},                       // on a wall
      {{0.2f, 0.9f, 0.1f}, {0, 1, 0}, /*fullSphere=*/true},
  };
  CaptureOptions o;
  o.cubeResolution = 16;
  auto r = gl.capture(pts, o);
  ASSERT_TRUE(r.ok()) << r.message();
  for (size_t i = 0; i < pts.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double expected = kPi * le[c];
      EXPECT_NEAR(irradiance(*r, i, pts[i].normal, c), expected, 0.01 * expected) << "point " << i << " channel " << c;
    }
  EXPECT_EQ(r->backFaceFraction[0], 0.0f) << "the room's walls face inward";
  // The full-sphere point: SH DC of a uniform sphere, sqrt(4π)·Le.
  EXPECT_NEAR(r->sh[4].c[0].y, std::sqrt(4.0 * kPi) * le.y, 0.01 * std::sqrt(4.0 * kPi) * le.y);
}

// The same furnace, the radiance given as the previous pass's lightmap page instead of emission.
TEST(GlCapture, WhiteFurnaceLightmapPage) {
  Scene s;
  const int mat = glim::test::addMaterial(s, glm::vec3(0.8f));
  glim::test::addBox(s, {-1, 0, -1}, {1, 2, 1}, /*inward=*/true, mat);
  GL_CAPTURE_OR_SKIP(gl, s);
  GlRadianceScene field;
  GlRadiancePage page;
  page.width = page.height = 8;
  page.rgb.assign(size_t(8 * 8 * 3), 0.75f);
  field.pages.push_back(page);
  field.instances.push_back({0, glm::vec2(1.0f), glm::vec2(0.0f), glm::vec3(0.0f), {}});
  ASSERT_TRUE(gl.setRadiance(field).ok());
  CaptureOptions o;
  o.cubeResolution = 16;
  auto r = gl.capture({{{0, 1, 0}, {0, 1, 0}}, {{0.5f, 0, 0.5f}, {0, 1, 0}}}, o);
  ASSERT_TRUE(r.ok()) << r.message();
  for (size_t i = 0; i < 2; ++i) EXPECT_NEAR(irradiance(*r, i, {0, 1, 0}), kPi * 0.75, 0.01 * kPi * 0.75) << i;
}

// Seen from outside, the same room's walls are back faces: they block the sky, send nothing
// (single-sided) and are counted, as the Embree capture reports them to its RadianceFn.
TEST(GlCapture, BackFacesOccludeAndAreCounted) {
  Scene s;
  const int mat = glim::test::addMaterial(s, glm::vec3(0.0f), glm::vec3(1.0f));
  glim::test::addBox(s, {-1, 0, -1}, {1, 2, 1}, /*inward=*/false, mat);  // faces outward
  GL_CAPTURE_OR_SKIP(gl, s);
  GlRadianceScene field;
  field.emissiveFromScene(s);
  field.sky = glm::vec3(3.0f);
  ASSERT_TRUE(gl.setRadiance(field).ok());
  CaptureOptions o;
  o.cubeResolution = 8;
  auto r = gl.capture({{{0, 1, 0}, {0, 1, 0}, true}}, o);
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_FLOAT_EQ(r->backFaceFraction[0], 1.0f);
  EXPECT_EQ(r->sh[0].c[0], glm::vec3(0.0f));
}

// Under a uniform sky over a huge black ground, a point facing up sees E = π·L; a full-sphere
// point in empty space has SH DC = Y0·4π·L = sqrt(4π)·L and no linear band.
TEST(GlCapture, UniformSkyOpen) {
  Scene s;
  const int mat = glim::test::addMaterial(s, glm::vec3(0.5f));
  glim::test::addGround(s, 1000.0f, mat);
  GL_CAPTURE_OR_SKIP(gl, s);
  GlRadianceScene field;
  field.sky = glm::vec3(0.7f, 1.0f, 1.3f);
  ASSERT_TRUE(gl.setRadiance(field).ok());
  CaptureOptions o;
  o.cubeResolution = 32;
  auto r = gl.capture({{{0, 0, 0}, {0, 1, 0}}, {{3.5f, 0, -7.25f}, {0, 1, 0}}}, o);
  ASSERT_TRUE(r.ok()) << r.message();
  for (size_t i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) {
      const double expected = kPi * field.sky[c];
      EXPECT_NEAR(irradiance(*r, i, {0, 1, 0}, c), expected, 0.005 * expected) << i << " " << c;
    }
  EXPECT_EQ(r->backFaceFraction[0], 0.0f);

  Scene empty;
  GL_CAPTURE_OR_SKIP(gl2, empty);
  ASSERT_TRUE(gl2.setRadiance(field).ok());
  auto e = gl2.capture({{{1, 2, 3}, {0, 1, 0}, /*fullSphere=*/true}}, o);
  ASSERT_TRUE(e.ok()) << e.message();
  for (int c = 0; c < 3; ++c) {
    const double dc = std::sqrt(4.0 * kPi) * field.sky[c];
    EXPECT_NEAR(e->sh[0].c[0][c], dc, 0.005 * dc);
    for (int k = 1; k < 4; ++k) EXPECT_NEAR(e->sh[0].c[size_t(k)][c], 0.0, 1e-5 * dc);
  }
}

// An equirect sky with a different colour in every direction: the GL projection equals the CPU one
// (cube_sh.h) over the same texel centres, which checks every face's orientation.
TEST(GlCapture, EquirectSkyMatchesCpuProjection) {
  Scene empty;
  GL_CAPTURE_OR_SKIP(gl, empty);
  GlRadianceScene field;
  Sky sky;
  sky.type = SkyType::Image;
  sky.imageWidth = 64;
  sky.imageHeight = 32;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      sky.imageRgb.push_back(float(x) / 64.0f);
      sky.imageRgb.push_back(float(y) / 32.0f);
      sky.imageRgb.push_back(x < 16 ? 2.0f : 0.25f);
    }
  field.skyWidth = sky.imageWidth;
  field.skyHeight = sky.imageHeight;
  field.skyRgb = sky.imageRgb;
  ASSERT_TRUE(gl.setRadiance(field).ok());
  CaptureOptions o;
  o.cubeResolution = 16;
  auto r = gl.capture({{{0, 0, 0}, {0, 1, 0}, true}}, o);
  ASSERT_TRUE(r.ok()) << r.message();
  const CubeLayout layout = makeCubeLayout(16);
  std::vector<glm::vec3> L;
  for (const glm::vec3& d : layout.centres) L.push_back(skyRadiance(sky, d));
  const glim::math::Sh1Rgb ref = projectCubeToSh(layout, L.data());
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(r->sh[0].c[size_t(k)][c], ref.c[size_t(k)][c], 2e-3 * std::max(1.0f, std::abs(ref.c[0][c])))
          << "coefficient " << k << " channel " << c;
}

// Points on the gazebo's triangles (seeded), normals from the triangles.
std::vector<CapturePoint> surfacePoints(const Scene& s, size_t count, uint32_t seed) {
  struct Tri { glm::vec3 a, b, c; };
  std::vector<Tri> tris;
  for (const Instance& inst : s.instances) {
    if (inst.dynamic || inst.mesh < 0) continue;
    for (const Primitive& p : s.meshes[size_t(inst.mesh)].primitives)
      for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        auto w = [&](uint32_t i) { return glm::vec3(inst.transform * glm::vec4(p.positions[i], 1.0f)); };
        tris.push_back({w(p.indices[t]), w(p.indices[t + 1]), w(p.indices[t + 2])});
      }
  }
  std::vector<CapturePoint> pts;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, tris.size() - 1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  while (pts.size() < count) {
    const Tri& t = tris[pick(rng)];
    const glm::vec3 n = glm::cross(t.b - t.a, t.c - t.a);
    if (!(glm::length(n) > 1e-8f)) continue;
    float r1 = u(rng), r2 = u(rng);
    if (r1 + r2 > 1.0f) { r1 = 1.0f - r1; r2 = 1.0f - r2; }
    pts.push_back({t.a + r1 * (t.b - t.a) + r2 * (t.c - t.a), glm::normalize(n)});
  }
  return pts;
}

// Sky visibility of the gazebo (unit sky, black geometry) by both backends at the same cube
// resolution and the same directions (texel centres): open fraction = DC / (Y0·2π). They differ
// where a texel centre's ray and the rasteriser's coverage rule disagree on a silhouette edge
// (ray-triangle intersection against GL's top-left fill rule, edge to edge, with watertight meshes
// both close the gaps), near the eye (the GL near plane drops what is closer than 1 % of the normal
// offset; Embree starts at t = 0) and in float precision of the projection (the GL path takes the
// direction from the rasterised pixel centre, the Embree path from the texel centre in float).
// Each texel's footprint is the same: one sample at its centre for both.
TEST(GlCapture, GazeboSkyVisibilityMatchesEmbree) {
  GAZEBO_UNDER_A_UNIT_SKY_OR_SKIP(scene, gl);
  auto embree = makeEmbreeCapture(*scene);
  ASSERT_TRUE(embree.ok()) << embree.message();
  const std::vector<CapturePoint> pts = surfacePoints(*scene, 300, 5);
  CaptureOptions o;
  o.cubeResolution = 16;
  o.occlusionOnly = true;
  auto g = gl.capture(pts, o);
  ASSERT_TRUE(g.ok()) << g.message();
  const CaptureResult e = (*embree)->capture(pts, [](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
  }, o);
  const double norm = glim::math::kShY0 * 2.0 * kPi;
  double se = 0.0, worst = 0.0, meanOpen = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double a = g->sh[i].c[0].x / norm, b = e.sh[i].c[0].x / norm;
    se += (a - b) * (a - b);
    worst = std::max(worst, std::abs(a - b));
    meanOpen += b / double(pts.size());
  }
  const double rmse = std::sqrt(se / double(pts.size()));
  std::printf("gazebo open fraction, %zu points, N = 16: mean %.4f, RMSE GL - Embree %.5f, worst %.4f, GL rays %llu, Embree rays %llu\n",
              pts.size(), meanOpen, rmse, worst, (unsigned long long)g->stats.rays, (unsigned long long)e.stats.rays);
  EXPECT_LE(rmse, 0.003);
  EXPECT_EQ(g->stats.rays, e.stats.rays) << "the same texels above each normal";
  EXPECT_GT(meanOpen, 0.1);
  EXPECT_LT(meanOpen, 0.95);
}

// The same bytes twice on one driver (two captures of one GlCapture, and a second GlCapture).
TEST(GlCapture, SameBytesTwice) {
  Scene s;
  const int lit = glim::test::addMaterial(s, glm::vec3(0.5f), glm::vec3(0.3f, 2.0f, 0.1f));
  const int plain = glim::test::addMaterial(s, glm::vec3(0.5f));
  glim::test::addGround(s, 20.0f, plain);
  glim::test::addBox(s, {-1, 0, -1}, {1, 2, 1}, /*inward=*/false, lit);
  glim::test::addBox(s, {2, 0, -3}, {4, 1, 3}, /*inward=*/false, plain);
  GlRadianceScene field;
  field.emissiveFromScene(s);
  field.sky = glm::vec3(0.4f, 0.6f, 1.0f);
  GlRadiancePage page;
  page.width = page.height = 16;
  for (int k = 0; k < 16 * 16 * 3; ++k) page.rgb.push_back(float(k % 7) * 0.1f);
  field.pages.push_back(page);
  field.instances = {{0, glm::vec2(1.0f), glm::vec2(0.0f), glm::vec3(0.0f), {}},
                     {-1, glm::vec2(1.0f), glm::vec2(0.0f), glm::vec3(0.0f), {}},
                     {0, glm::vec2(0.5f), glm::vec2(0.25f), glm::vec3(0.05f), {}}};
  std::vector<CapturePoint> pts;
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  for (int i = 0; i < 200; ++i) pts.push_back({{u(rng), 0.0f, u(rng)}, {0, 1, 0}, i % 10 == 0});
  CaptureOptions o;
  o.cubeResolution = 12;
  GL_CAPTURE_OR_SKIP(gl, s);
  ASSERT_TRUE(gl.setRadiance(field).ok());
  auto a = gl.capture(pts, o);
  auto b = gl.capture(pts, o);
  ASSERT_TRUE(a.ok() && b.ok());
  GL_CAPTURE_OR_SKIP(gl2, s);
  ASSERT_TRUE(gl2.setRadiance(field).ok());
  auto c = gl2.capture(pts, o);
  ASSERT_TRUE(c.ok());
  // Clearing each face's scissor rectangle instead of the whole atlas: the reduction reads no
  // texel outside those rectangles, so the same bytes.
  GlCaptureSetup perFace;
  perFace.clearPerFace = true;
  auto gl3 = GlCapture::create(s, perFace);
  ASSERT_TRUE(gl3.ok()) << gl3.message();
  ASSERT_TRUE((*gl3)->setRadiance(field).ok());
  std::vector<CapturePoint> others = pts;  // a first call leaves other pictures in the atlas
  for (CapturePoint& q : others) q.position += glm::vec3(0.5f, 0.0f, -0.25f);
  ASSERT_TRUE((*gl3)->capture(others, o).ok());
  auto d = (*gl3)->capture(pts, o);
  ASSERT_TRUE(d.ok());
  const size_t bytes = pts.size() * sizeof(glim::math::Sh1Rgb);
  EXPECT_EQ(std::memcmp(a->sh.data(), b->sh.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a->sh.data(), c->sh.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a->sh.data(), d->sh.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(a->backFaceFraction.data(), c->backFaceFraction.data(), pts.size() * sizeof(float)), 0);
  double sum = 0.0;
  for (const auto& sh : a->sh) sum += sh.c[0].y;
  EXPECT_GT(sum, 0.0) << "the scene is not black";
}

// Per-face triangle culling (and the horizon scissor) draws the same pixels as drawing everything:
// a field of small boxes around emissive-and-sky points.
TEST(GlCapture, ClusterCullingKeepsTheSameBytes) {
  Scene s;
  const int lit = glim::test::addMaterial(s, glm::vec3(0.5f), glm::vec3(0.2f, 0.9f, 0.4f));
  Primitive field;
  field.material = lit;
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int gz = 0; gz < 14; ++gz)
    for (int gx = 0; gx < 14; ++gx) {
      const glm::vec3 lo(float(gx) - 7.0f + 0.2f * u(rng), 1.5f * u(rng) - 0.5f, float(gz) - 7.0f + 0.2f * u(rng));
      const glm::vec3 hi = lo + glm::vec3(0.3f + 0.3f * u(rng), 0.2f + 1.5f * u(rng), 0.3f + 0.3f * u(rng));
      Scene one;
      glim::test::addClosedBox(one, lo, hi, /*inward=*/false);
      const Primitive& b = one.meshes[0].primitives[0];
      const uint32_t base = uint32_t(field.positions.size());
      field.positions.insert(field.positions.end(), b.positions.begin(), b.positions.end());
      for (uint32_t i : b.indices) field.indices.push_back(base + i);
    }
  Mesh mesh;
  mesh.primitives.push_back(field);
  s.meshes.push_back(mesh);
  Instance inst;
  inst.mesh = 0;
  s.instances.push_back(inst);
  GlRadianceScene radiance;
  radiance.emissiveFromScene(s);
  radiance.sky = glm::vec3(1.0f, 0.5f, 0.25f);
  std::vector<CapturePoint> pts;
  for (int i = 0; i < 60; ++i)
    pts.push_back({{u(rng) * 12.0f - 6.0f, u(rng) * 1.2f, u(rng) * 12.0f - 6.0f},
                   glm::normalize(glm::vec3(u(rng) - 0.5f, u(rng), u(rng) - 0.5f)), i % 4 == 0});
  CaptureOptions o;
  o.cubeResolution = 16;
  auto culled = GlCapture::create(s);
  if (!culled) GTEST_SKIP() << culled.message();
  GlCaptureSetup all;
  all.cullClusters = false;
  auto plain = GlCapture::create(s, all);
  ASSERT_TRUE(plain.ok()) << plain.message();
  ASSERT_TRUE((*culled)->setRadiance(radiance).ok());
  ASSERT_TRUE((*plain)->setRadiance(radiance).ok());
  auto a = (*culled)->capture(pts, o);
  auto b = (*plain)->capture(pts, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(std::memcmp(a->sh.data(), b->sh.data(), pts.size() * sizeof(glim::math::Sh1Rgb)), 0);
  EXPECT_EQ(std::memcmp(a->backFaceFraction.data(), b->backFaceFraction.data(), pts.size() * sizeof(float)), 0);
  double sky = 0.0;
  for (const auto& sh : a->sh) sky += sh.c[0].z;
  EXPECT_GT(sky, 0.0);
}

// The largest difference of the 12 SH values of GL against Embree, relative to the point's largest DC.
double shDifference(const CaptureResult& gl, const CaptureResult& embree, size_t i) {
  double dc = 1e-12, worst = 0.0;
  for (int c = 0; c < 3; ++c) dc = std::max(dc, double(std::abs(embree.sh[i].c[0][c])));
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, double(std::abs(gl.sh[i].c[size_t(k)][c] - embree.sh[i].c[size_t(k)][c])));
  return worst / dc;
}

// A vertex-lit room (every wall's four vertices a different radiance; no lightmap page) with a
// vertex-lit block inside: the GL render interpolates GlRadianceScene::Instance::vertexRadiance
// across each triangle as the radiosity's HitShader::fieldAt does with a ray hit's barycentrics.
// Against the Embree capture of the same texels with a RadianceFn doing that interpolation: the
// same directions, so they differ only on texels whose centre lies on an edge between two walls
// (the fill rule against the ray's intersection) and by float rounding: within 1 % of the DC.
TEST(GlCapture, VertexRadianceMatchesEmbree) {
  Scene s;
  const int mat = glim::test::addMaterial(s, glm::vec3(0.5f));
  glim::test::addBox(s, {-1, 0, -1}, {1, 2, 1}, /*inward=*/true, mat);
  glim::test::addBox(s, {0.2f, 0.0f, -0.6f}, {0.7f, 0.9f, -0.1f}, /*inward=*/false, mat);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<std::vector<std::vector<glm::vec3>>> lo(s.instances.size());  // [instance][primitive][vertex]
  GlRadianceScene field;
  field.sky = glm::vec3(50.0f);  // closed room: must not leak in
  for (size_t ii = 0; ii < s.instances.size(); ++ii) {
    for (const Primitive& p : s.meshes[size_t(s.instances[ii].mesh)].primitives) {
      lo[ii].emplace_back();
      for (size_t k = 0; k < p.positions.size(); ++k) lo[ii].back().push_back({0.2f + 2.0f * u(rng), 0.1f + u(rng), 3.0f * u(rng)});
    }
    GlRadianceScene::Instance fi;
    fi.vertexRadiance = lo[ii];
    field.instances.push_back(fi);
  }
  GL_CAPTURE_OR_SKIP(gl, s);
  ASSERT_TRUE(gl.setRadiance(field).ok());
  auto embree = makeEmbreeCapture(s);
  ASSERT_TRUE(embree.ok()) << embree.message();
  const RadianceFn interpolate = [&](const SurfaceHit& h, const glm::vec3&) {
    if (h.kind != SurfaceHit::Kind::Mesh || h.backFace) return glm::vec3(0.0f);
    const Primitive& p = s.meshes[size_t(s.instances[size_t(h.instance)].mesh)].primitives[size_t(h.primitive)];
    const uint32_t* idx = &p.indices[size_t(h.triangle) * 3];
    const auto& v = lo[size_t(h.instance)][size_t(h.primitive)];
    const float w1 = h.barycentric.x, w2 = h.barycentric.y, w0 = 1.0f - w1 - w2;
    return w0 * v[idx[0]] + w1 * v[idx[1]] + w2 * v[idx[2]];
  };
  const std::vector<CapturePoint> pts = {
      {{0, 1, 0}, {0, 1, 0}},
      {{-0.5f, 0, 0.5f}, {0, 1, 0}},
      {{-0.3f, 1.4f, 0.6f}, glm::normalize(glm::vec3(1, -1, -0.5f))},
      {{-1, 1.2f, -0.4f}, {1, 0, 0}},
      {{0.45f, 0.9f, -0.35f}, {0, 1, 0}},  // on top of the block
      {{-0.2f, 0.8f, 0.1f}, {0, 1, 0}, /*fullSphere=*/true},
  };
  CaptureOptions o;
  o.cubeResolution = 32;
  auto g = gl.capture(pts, o);
  ASSERT_TRUE(g.ok()) << g.message();
  const CaptureResult e = (*embree)->capture(pts, interpolate, o);
  for (size_t i = 0; i < pts.size(); ++i) {
    const double d = shDifference(*g, e, i);
    std::printf("vertex radiance, point %zu: GL E = %.4f, Embree E = %.4f, largest SH difference %.2e of the DC\n", i,
                irradiance(*g, i, pts[i].normal), irradiance(e, i, pts[i].normal), d);
    EXPECT_LE(d, 0.01) << "point " << i;
    EXPECT_GT(irradiance(*g, i, pts[i].normal, 2), 0.5) << "point " << i << " sees the vertex-lit walls";
  }
}

// A sphere and a rotated box shape light over a black ground under a dim sky, against the Embree
// capture (rays hit the exact sphere). With their radiance they shine; without it (a pass that
// does not see the emitters) they are black and still block the sky. The GL sphere is a UV sphere
// of 64 segments whose silhouette has the disc's area (GlCaptureSetup::sphereSegments): the two
// disagree only on texels whose centre falls between the polygon and the circle (≈ 0.1 % of the
// radius wide) or on an edge of the box; allowed 1 % of the DC at cube 32, as the vertex-lit test.
// Measured: 1.2e-7 of the DC at these 45 points, float rounding (no texel centre fell in between).
TEST(GlCapture, ShapeLightsMatchEmbree) {
  Scene s;
  const int mat = glim::test::addMaterial(s, glm::vec3(0.5f));
  glim::test::addGround(s, 50.0f, mat);
  ShapeLight sphere;
  sphere.type = ShapeType::Sphere;
  sphere.radius = 0.5f;
  sphere.transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 0.0f));
  sphere.radiance = glm::vec3(4.0f, 2.0f, 1.0f);
  s.shapeLights.push_back(sphere);
  ShapeLight box;
  box.type = ShapeType::Box;
  box.size = glm::vec3(0.6f, 0.4f, 0.8f);
  box.transform = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 1.0f, -0.5f)), 0.6f, glm::normalize(glm::vec3(1, 2, 0.5f)));
  box.radiance = glm::vec3(0.5f, 1.0f, 3.0f);
  s.shapeLights.push_back(box);
  GL_CAPTURE_OR_SKIP(gl, s);
  auto embree = makeEmbreeCapture(s);
  ASSERT_TRUE(embree.ok()) << embree.message();
  const std::vector<CapturePoint> named = {
      {{0, 0, 0}, {0, 1, 0}},         // under the sphere
      {{0.8f, 0, 0.3f}, {0, 1, 0}},
      {{1.4f, 0, -0.4f}, {0, 1, 0}},  // under the box
      {{0.5f, 1.2f, 0.2f}, {0, 1, 0}, /*fullSphere=*/true},
      {{0.0f, 2.0f, 0.0f}, {0, 1, 0}, /*fullSphere=*/true},  // inside the sphere: back faces
  };
  std::vector<CapturePoint> pts = named;
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-2.5f, 2.5f);
  for (int i = 0; i < 40; ++i) pts.push_back({{u(rng), 0.0f, u(rng)}, {0, 1, 0}});
  CaptureOptions o;
  o.cubeResolution = 32;
  const glm::vec3 skyL(0.2f, 0.3f, 0.4f);
  for (int lit = 1; lit >= 0; --lit) {
    GlRadianceScene field;
    field.sky = skyL;
    if (lit) field.shapeLightsFromScene(s);
    ASSERT_TRUE(gl.setRadiance(field).ok());
    auto g = gl.capture(pts, o);
    ASSERT_TRUE(g.ok()) << g.message();
    const CaptureResult e = (*embree)->capture(pts, [&](const SurfaceHit& h, const glm::vec3&) {
      if (h.kind == SurfaceHit::Kind::Miss) return skyL;
      if (h.kind == SurfaceHit::Kind::ShapeLight && lit) return s.shapeLights[size_t(h.shapeLight)].radiance;
      return glm::vec3(0.0f);
    }, o);
    double worst = 0.0;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double d = shDifference(*g, e, i);
      if (i < named.size())
        std::printf("shape lights %s, point %zu: GL E = %.4f, Embree E = %.4f, largest SH difference %.2e of the DC\n",
                    lit ? "lit" : "black", i, irradiance(*g, i, pts[i].normal), irradiance(e, i, pts[i].normal), d);
      if (i != 4 || lit) worst = std::max(worst, d);
      if (i == 4 && !lit) {
        EXPECT_EQ(g->sh[i].c[0], glm::vec3(0.0f)) << "inside a black sphere";
      } else {
        EXPECT_LE(d, 0.01) << (lit ? "lit" : "black") << " point " << i;
      }
      EXPECT_NEAR(g->backFaceFraction[i], e.backFaceFraction[i], 0.002) << i;
    }
    std::printf("shape lights %s, %zu points: largest SH difference %.2e of the DC\n", lit ? "lit" : "black", pts.size(), worst);
    EXPECT_FLOAT_EQ(g->backFaceFraction[4], 1.0f) << "inside the sphere every texel sees its inside";
  }
}

// Turned cubes (CaptureOptions::cubeFrame: Normal, Twisted) against the Embree capture of the same
// turned directions: a vertex-lit ground and box under an equirect sky (so that the sky's lookup
// and the linear band are turned back to the world's frame correctly), points on tilted faces and
// the ground, and two probes (fullSphere: always the world's cube). Each point keeps 3N² texels,
// as the Embree capture traces. Allowed 1 % of the DC, as the other GL–Embree comparisons.
TEST(GlCapture, TurnedCubesMatchEmbree) {
  Scene s;
  const int mat = glim::test::addMaterial(s, glm::vec3(0.5f));
  glim::test::addGround(s, 20.0f, mat);
  glim::test::addBox(s, {0.2f, 0.0f, -0.6f}, {0.9f, 1.1f, 0.1f}, /*inward=*/false, mat);
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<std::vector<std::vector<glm::vec3>>> lo(s.instances.size());
  GlRadianceScene field;
  for (size_t ii = 0; ii < s.instances.size(); ++ii) {
    for (const Primitive& p : s.meshes[size_t(s.instances[ii].mesh)].primitives) {
      lo[ii].emplace_back();
      for (size_t k = 0; k < p.positions.size(); ++k) lo[ii].back().push_back({0.2f + u(rng), 0.5f * u(rng), 2.0f * u(rng)});
    }
    GlRadianceScene::Instance fi;
    fi.vertexRadiance = lo[ii];
    field.instances.push_back(fi);
  }
  Sky sky;
  sky.type = SkyType::Image;
  sky.imageWidth = 64;
  sky.imageHeight = 32;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      sky.imageRgb.push_back(0.5f + float(x) / 64.0f);
      sky.imageRgb.push_back(2.0f * float(y) / 32.0f);
      sky.imageRgb.push_back(x < 16 ? 3.0f : 0.25f);
    }
  field.skyWidth = sky.imageWidth;
  field.skyHeight = sky.imageHeight;
  field.skyRgb = sky.imageRgb;
  GL_CAPTURE_OR_SKIP(gl, s);
  ASSERT_TRUE(gl.setRadiance(field).ok());
  auto embree = makeEmbreeCapture(s);
  ASSERT_TRUE(embree.ok()) << embree.message();
  const RadianceFn shade = [&](const SurfaceHit& h, const glm::vec3& d) {
    if (h.kind == SurfaceHit::Kind::Miss) return skyRadiance(sky, d);
    if (h.kind != SurfaceHit::Kind::Mesh || h.backFace) return glm::vec3(0.0f);
    const Primitive& p = s.meshes[size_t(s.instances[size_t(h.instance)].mesh)].primitives[size_t(h.primitive)];
    const uint32_t* idx = &p.indices[size_t(h.triangle) * 3];
    const auto& v = lo[size_t(h.instance)][size_t(h.primitive)];
    const float w1 = h.barycentric.x, w2 = h.barycentric.y, w0 = 1.0f - w1 - w2;
    return w0 * v[idx[0]] + w1 * v[idx[1]] + w2 * v[idx[2]];
  };
  std::vector<CapturePoint> pts = {
      {{0.0f, 0.0f, -0.2f}, {0, 1, 0}},                                  // beside the box
      {{0.2f, 0.5f, -0.3f}, {-1, 0, 0}},                                 // on its side
      {{0.5f, 1.1f, -0.2f}, {0, 1, 0}},                                  // on top
      {{-0.4f, 0.3f, 0.5f}, glm::normalize(glm::vec3(0.6f, 0.5f, -0.6f))},  // tilted, facing the box
      {{-0.3f, 0.4f, -0.1f}, glm::normalize(glm::vec3(0.2f, 0.3f, 0.9f))},
      {{0.4f, 0.6f, 0.5f}, {0, 1, 0}, /*fullSphere=*/true},
      {{-1.0f, 0.8f, 0.0f}, {0, 1, 0}, /*fullSphere=*/true},
  };
  std::uniform_real_distribution<float> w(-1.5f, 1.5f);
  for (int i = 0; i < 30; ++i) pts.push_back({{w(rng), 0.0f, w(rng)}, {0, 1, 0}});
  const int n = 16;
  for (CubeFrame frame : {CubeFrame::Normal, CubeFrame::Twisted}) {
    CaptureOptions o;
    o.cubeResolution = n;
    o.cubeFrame = frame;
    auto g = gl.capture(pts, o);
    ASSERT_TRUE(g.ok()) << g.message();
    const CaptureResult e = (*embree)->capture(pts, shade, o);
    double worst = 0.0;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double d = shDifference(*g, e, i);
      worst = std::max(worst, d);
      EXPECT_LE(d, 0.01) << (frame == CubeFrame::Normal ? "normal" : "twisted") << " point " << i;
    }
    std::printf("turned cubes (%s), %zu points, N = %d: largest SH difference %.2e of the DC\n",
                frame == CubeFrame::Normal ? "normal" : "twisted", pts.size(), n, worst);
    EXPECT_EQ(g->stats.rays, e.stats.rays);
    EXPECT_EQ(g->stats.rays, uint64_t(pts.size() - 2) * uint64_t(3 * n * n) + 2 * uint64_t(6 * n * n));
  }
  // Not the world's cube: the tilted points see other directions.
  CaptureOptions o;
  o.cubeResolution = n;
  auto world = gl.capture(pts, o);
  ASSERT_TRUE(world.ok()) << world.message();
  o.cubeFrame = CubeFrame::Normal;
  auto normal = gl.capture(pts, o);
  ASSERT_TRUE(normal.ok()) << normal.message();
  EXPECT_NE(world->sh[3].c[0], normal->sh[3].c[0]);
  EXPECT_EQ(world->sh[5].c[0], normal->sh[5].c[0]) << "a probe keeps the world's cube";
}

TEST(GlCapture, RefusesSamplersItDoesNotRender) {
  Scene s;
  GL_CAPTURE_OR_SKIP(gl, s);
  CaptureOptions o;
  o.jitter = true;
  EXPECT_FALSE(gl.capture({{}}, o).ok());
  o.jitter = false;
  o.sampler = CaptureSampler::Hemisphere;
  EXPECT_FALSE(gl.capture({{}}, o).ok());
}


// A regression case from the gazebo's sky-occlusion bake with twisted cubes (res 40): a point whose
// face sees a triangle almost edge-on, in a tile position where llvmpipe's rasteriser covers a
// pixel centre just outside that sliver; the perspective-correct interpolation there divides by a
// 1/w near 0 and gave NaN radiance, which the projection summed into the point's SH (and, for the
// other points of the batch in the same columns, theirs). The render shader now sends such fragments
// to the cleared depth, where they fail the depth test.
// Every point must come out finite and as it does when captured alone.
TEST(GlCapture, EdgeOnSliversGiveNoNonFiniteValues) {
  GAZEBO_UNDER_A_UNIT_SKY_OR_SKIP(scene, gl);
  CapturePoint p{{-0.330556005f, 0.497996002f, -0.0817176327f}, {1, 0, 0}};
  p.sampleKey = 88051;
  CapturePoint q{{-0.333448648f, 0.0818030015f, 0.167247459f}, {0, 1, 0}};
  q.sampleKey = 191552;
  CaptureOptions o;
  o.cubeResolution = 40;
  o.cubeFrame = CubeFrame::Twisted;
  o.normalOffset = 1e-4f;
  o.seed = 7920;
  auto alone = gl.capture({p, q}, o);
  ASSERT_TRUE(alone.ok()) << alone.message();
  std::vector<CapturePoint> many(512, q);
  many[282] = p;
  auto r = gl.capture(many, o);
  ASSERT_TRUE(r.ok()) << r.message();
  size_t notFinite = 0, differ = 0;
  for (size_t i = 0; i < many.size(); ++i) {
    const glim::math::Sh1Rgb& want = alone->sh[i == 282 ? 0 : 1];
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 3; ++c) {
        const float v = r->sh[i].c[size_t(k)][c];
        notFinite += std::isfinite(v) ? 0 : 1;
        differ += std::abs(v - want.c[size_t(k)][c]) <= 1e-5f * std::max(1.0f, std::abs(want.c[0][c])) ? 0 : 1;
      }
  }
  EXPECT_EQ(notFinite, 0u);
  EXPECT_EQ(differ, 0u) << "a point's result does not depend on its tile";
}

}  // namespace
