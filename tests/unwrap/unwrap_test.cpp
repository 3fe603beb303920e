// Automatic lightmap UVs (cooker/unwrap): charts of a cube and a sphere, stretch,
// no overlap, padding, determinism, degenerate input, the skyline packer.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <random>
#include <set>

#include "cooker/atlas/skyline_packer.h"
#include "cooker/unwrap/parametrise_chart.h"
#include "cooker/unwrap/unwrap.h"
#include "unwrap_test_meshes.h"

namespace {

using namespace glim::cook;
using namespace glim::cook::test;

bool contains(const std::vector<std::string>& warnings, const std::string& what) {
  for (const std::string& w : warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}

// The smallest Chebyshev distance between texels of two different charts (0 = a shared texel).
int closestCharts(const std::vector<int32_t>& owner, int width, int height) {
  int best = 1 << 30;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int32_t c = owner[size_t(y) * size_t(width) + size_t(x)];
      if (c == -1) continue;
      if (c == -2) return 0;
      for (int dy = -3; dy <= 3; ++dy)
        for (int dx = -3; dx <= 3; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= width || v >= height) continue;
          const int32_t d = owner[size_t(v) * size_t(width) + size_t(u)];
          if (d >= 0 && d != c) best = std::min(best, std::max(std::abs(dx), std::abs(dy)));
        }
    }
  return best;
}

void expectValidUv1(const Mesh& m) {
  for (const Primitive& p : m.primitives) {
    ASSERT_EQ(p.uv1.size(), p.positions.size());
    if (!p.normals.empty()) {
      EXPECT_EQ(p.normals.size(), p.positions.size());
    }
    for (const glm::vec2& u : p.uv1) {
      EXPECT_GE(u.x, 0.0f);
      EXPECT_GE(u.y, 0.0f);
      EXPECT_LE(u.x, 1.0f);
      EXPECT_LE(u.y, 1.0f);
    }
    for (uint32_t i : p.indices) ASSERT_LT(i, p.positions.size());
  }
}

TEST(Unwrap, CubeGivesSixDistortionFreeCharts) {
  for (bool split : {false, true}) {
    Mesh m = cubeMesh(split);
    UnwrapOptions o;
    o.texelsPerUnit = 16;
    auto r = unwrapMesh(m, o, "cube");
    ASSERT_TRUE(r.ok()) << r.message();
    EXPECT_EQ(r->charts, 6) << "split faces " << split;
    EXPECT_EQ(r->projectedCharts, 6u);
    EXPECT_NEAR(r->l2Stretch, 1.0, 1e-6);
    EXPECT_NEAR(r->lInfStretch, 1.0, 1e-6);
    expectValidUv1(m);
    ASSERT_TRUE(m.lightmapGrid.has_value());
    // Each face is 16 texels a side: its rectangle holds 16 + 1.
    EXPECT_GE(m.lightmapGrid->width * m.lightmapGrid->height, 6 * 17 * 17);
    EXPECT_EQ(m.primitives[0].positions.size(), 24u) << "every corner split among its 3 faces";
  }
}

TEST(Unwrap, SphereChartsHaveLowStretch) {
  Mesh m = sphereMesh(4);  // 5,120 triangles
  UnwrapOptions o;
  o.texelsPerUnit = 32;
  auto r = unwrapMesh(m, o, "sphere");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_LE(r->l2Stretch, 1.1);
  EXPECT_GE(r->l2Stretch, 1.0);  // the metric's lower bound: the sphere cannot be flattened
  EXPECT_LT(r->charts, 40);
  EXPECT_GE(r->charts, 2);  // a closed surface cannot be one chart
  EXPECT_EQ(r->foldedCharts, 0u);
  std::printf("sphere: %d charts, L2 %.4f, Linf %.4f, occupancy %.3f\n", r->charts, r->l2Stretch, r->lInfStretch,
              r->occupancy);
  expectValidUv1(m);
}

TEST(Unwrap, StretchMetricSeesDistortion) {
  // A unit right triangle mapped to itself, then stretched 2× along u.
  std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  std::vector<glm::dvec2> same = {{0, 0}, {1, 0}, {0, 1}}, wide = {{0, 0}, {2, 0}, {0, 1}};
  EXPECT_NEAR(unwrap::measureStretch(p, same).l2, 1.0, 1e-12);
  // Anisotropic: singular values 1/2 and 1 of the inverse map, normalised by sqrt(2).
  const unwrap::Stretch s = unwrap::measureStretch(p, wide);
  EXPECT_NEAR(s.l2, std::sqrt((0.25 + 1.0) / 2.0) * std::sqrt(2.0), 1e-12);
  EXPECT_GT(s.l2, 1.05);
  std::vector<glm::dvec2> mirrored = {{0, 0}, {0, 1}, {1, 0}};
  EXPECT_EQ(unwrap::measureStretch(p, mirrored).flipped, 1u);
}

// Every texel touched by a chart belongs to that chart alone, and charts are at least
// 2 empty texels apart (Chebyshev distance ≥ 3), on meshes with many charts.
TEST(Unwrap, ChartsNeverOverlapAndKeepTwoTexelsApart) {
  std::vector<Mesh> meshes = {sphereMesh(3), terrainMesh(60, 10.0f, 2.0f), cubeMesh(false)};
  for (size_t k = 0; k < meshes.size(); ++k) {
    Mesh& m = meshes[k];
    UnwrapOptions o;
    o.texelsPerUnit = k == 1 ? 6 : 24;
    auto r = unwrapMesh(m, o, "mesh");
    ASSERT_TRUE(r.ok()) << r.message();
    size_t collisions = 0;
    const std::vector<int32_t> owner = chartRaster(m, r->chartOfTriangle, r->width, r->height, collisions);
    EXPECT_EQ(collisions, 0u) << "mesh " << k;
    EXPECT_GE(closestCharts(owner, r->width, r->height), 3) << "mesh " << k << ", " << r->charts << " charts";
    std::set<int32_t> seen(r->chartOfTriangle.begin(), r->chartOfTriangle.end());
    EXPECT_EQ(int(seen.size()), r->charts);
  }
}

TEST(Unwrap, SameBytesForAnyThreadCount) {
  Mesh base = sphereMesh(4);
  base.primitives.push_back(terrainMesh(40, 5.0f, 1.0f).primitives[0]);
  std::vector<Mesh> results;
  for (int threads : {1, 2, 5}) {
    Mesh m = base;
    UnwrapOptions o;
    o.threads = threads;
    ASSERT_TRUE(unwrapMesh(m, o, "mesh").ok());
    results.push_back(m);
  }
  for (size_t i = 1; i < results.size(); ++i)
    for (size_t p = 0; p < base.primitives.size(); ++p) {
      const Primitive &a = results[0].primitives[p], &b = results[i].primitives[p];
      ASSERT_EQ(a.uv1.size(), b.uv1.size());
      EXPECT_EQ(0, std::memcmp(a.uv1.data(), b.uv1.data(), a.uv1.size() * sizeof(glm::vec2)));
      EXPECT_EQ(a.indices, b.indices);
    }
}

TEST(Unwrap, ZeroAreaTrianglesAreWarnedAndMappedToAPoint) {
  Mesh m = cubeMesh(false);
  Primitive& p = m.primitives[0];
  p.positions.push_back({0.5f, 0.5f, 0.5f});
  const uint32_t extra = uint32_t(p.positions.size() - 1);
  p.indices.insert(p.indices.end(), {0, 1, 1, extra, extra, extra, 0, 1, 0});  // repeated corners, a point
  p.positions.push_back({2, 0, 0});
  p.indices.insert(p.indices.end(), {0, 1, uint32_t(p.positions.size() - 1)});  // collinear
  UnwrapOptions o;
  auto r = unwrapMesh(m, o, "cube with slivers");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->zeroAreaTriangles, 4u);
  EXPECT_TRUE(contains(r->warnings, "cube with slivers: 4 zero-area triangles")) << (r->warnings.empty() ? "" : r->warnings[0]);
  EXPECT_EQ(r->charts, 7);  // six faces and the point
  expectValidUv1(m);
  Mesh allZero;
  allZero.primitives.push_back(Primitive{});
  allZero.primitives[0].positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  allZero.primitives[0].indices = {0, 1, 2};
  auto bad = unwrapMesh(allZero, o, "line.gltf: mesh 0");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("line.gltf: mesh 0: unwrap: every triangle has zero area"), std::string::npos);
}

TEST(Unwrap, NonManifoldEdgesBecomeSeams) {
  // Three quads sharing one edge (a paddle wheel), plus a triangle wound the other way.
  Mesh m;
  Primitive p;
  p.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, 1, 0}, {0, 0, 1}, {0, 1, 1}};
  p.indices = {0, 2, 3, 0, 3, 1, 0, 1, 5, 0, 5, 4, 0, 7, 1, 0, 6, 7};
  m.primitives.push_back(p);
  UnwrapOptions o;
  auto r = unwrapMesh(m, o, "wheel");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->nonManifoldEdges, 1u);
  EXPECT_TRUE(contains(r->warnings, "wheel: 1 non-manifold edges"));
  EXPECT_GE(r->charts, 2);
  size_t collisions = 0;
  chartRaster(m, r->chartOfTriangle, r->width, r->height, collisions);
  EXPECT_EQ(collisions, 0u);
  expectValidUv1(m);
}

TEST(Unwrap, OneTriangle) {
  Mesh m;
  m.primitives.push_back(Primitive{});
  m.primitives[0].positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  m.primitives[0].indices = {0, 1, 2};
  UnwrapOptions o;
  auto r = unwrapMesh(m, o, "one");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->charts, 1);
  EXPECT_NEAR(r->l2Stretch, 1.0, 1e-9);
  expectValidUv1(m);
  Mesh empty;
  EXPECT_FALSE(unwrapMesh(empty, o, "empty").ok());
}

TEST(Unwrap, AMillionDisconnectedTriangles) {
  Mesh m;
  Primitive p;
  const int n = 1000000;
  p.positions.reserve(size_t(n) * 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> at(0.0f, 100.0f);
  for (int i = 0; i < n; ++i) {
    const glm::vec3 o(at(rng), at(rng), at(rng));
    p.positions.insert(p.positions.end(), {o, o + glm::vec3(0.02f, 0, 0), o + glm::vec3(0, 0.02f, 0.01f)});
    p.indices.insert(p.indices.end(), {uint32_t(3 * i), uint32_t(3 * i + 1), uint32_t(3 * i + 2)});
  }
  m.primitives.push_back(std::move(p));
  UnwrapOptions o;
  o.texelsPerUnit = 16;
  o.maxLayoutSize = 8192;
  const auto start = std::chrono::steady_clock::now();
  auto r = unwrapMesh(m, o, "dust");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_EQ(r->charts, n);
  EXPECT_LE(std::max(r->width, r->height), 8192);
  std::printf("1e6 disconnected triangles: %.1f s, layout %d×%d\n", seconds, r->width, r->height);
  expectValidUv1(m);
}

TEST(Unwrap, BadOptionsAreErrors) {
  Mesh m = cubeMesh();
  UnwrapOptions o;
  o.padding = 1;
  auto r = unwrapMesh(m, o, "cube");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("padding"), std::string::npos);
  o = UnwrapOptions{};
  o.texelsPerUnit = 0;
  EXPECT_FALSE(unwrapMesh(m, o, "cube").ok());
  EXPECT_FALSE(m.lightmapGrid.has_value()) << "an error leaves the mesh unchanged";
}

TEST(Unwrap, LayoutTooLargeIsMadeAtALowerDensity) {
  Mesh m = sphereMesh(3, 10.0f);
  UnwrapOptions o;
  o.texelsPerUnit = 100;
  o.maxLayoutSize = 512;
  auto r = unwrapMesh(m, o, "big sphere");
  ASSERT_TRUE(r.ok()) << r.message();
  EXPECT_LE(std::max(r->width, r->height), 512);
  EXPECT_LT(r->texelsPerUnit, 100.0);
  EXPECT_TRUE(contains(r->warnings, "big sphere: lightmap layout too large"));
}

TEST(Skyline, PlacesWithoutOverlapInsideTheStrip) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> side(1, 30);
  SkylinePacker packer(200);
  std::vector<PackedRect> placed;
  long long area = 0;
  for (int i = 0; i < 600; ++i) {
    const int w = side(rng), h = side(rng);
    auto r = packer.insert(w, h);
    ASSERT_TRUE(r.has_value());
    EXPECT_GE(r->x, 0);
    EXPECT_LE(r->x + r->width, 200);
    for (const PackedRect& q : placed)
      ASSERT_FALSE(r->x < q.x + q.width && q.x < r->x + r->width && r->y < q.y + q.height && q.y < r->y + r->height);
    placed.push_back(*r);
    area += static_cast<long long>(w) * h;
  }
  EXPECT_GT(double(area) / (200.0 * packer.height()), 0.6);
  EXPECT_FALSE(packer.insert(201, 1).has_value());
}

}  // namespace
