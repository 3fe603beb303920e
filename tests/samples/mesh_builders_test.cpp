// Unit tests of the generator's geometry: chart layout, boxes, spheres.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "samples/make_sample/box_mesh.h"
#include "samples/make_sample/chart_layout.h"
#include "samples/make_sample/courtyard.h"
#include "samples/make_sample/sphere_mesh.h"

namespace glim::sample {
namespace {

struct Rect {
  glm::dvec2 lo, hi;
};

Rect placedRect(const ChartPlacement& c) {
  const glm::dvec2 size = glm::dvec2(c.rotated ? c.height : c.width, c.rotated ? c.width : c.height) * c.scale;
  return {c.origin, c.origin + size};
}

TEST(ChartLayout, KeepsAGutterBetweenChartsAndFromTheBorder) {
  // A deterministic mix of long, flat and square charts (a wall's faces and more).
  std::vector<ChartSize> charts = {{40, 4}, {40, 4}, {40, 0.4}, {0.4, 4}, {0.4, 4}, {3, 3}, {1, 7}, {0.2, 0.2}};
  const double gutter = 0.5;
  const ChartLayout layout = layoutCharts(charts, gutter);
  ASSERT_EQ(layout.charts.size(), charts.size());
  const double uvGutter = gutter / layout.sideMetres;
  for (size_t i = 0; i < charts.size(); ++i) {
    const Rect a = placedRect(layout.charts[i]);
    EXPECT_DOUBLE_EQ(layout.charts[i].scale, 1.0 / layout.sideMetres);  // one density for all
    EXPECT_GE(a.lo.x, 0.5 * uvGutter - 1e-12);
    EXPECT_GE(a.lo.y, 0.5 * uvGutter - 1e-12);
    EXPECT_LE(a.hi.x, 1.0 - 0.5 * uvGutter + 1e-12);
    EXPECT_LE(a.hi.y, 1.0 - 0.5 * uvGutter + 1e-12);
    for (size_t j = i + 1; j < charts.size(); ++j) {
      const Rect b = placedRect(layout.charts[j]);
      const double gapX = std::max(b.lo.x - a.hi.x, a.lo.x - b.hi.x);
      const double gapY = std::max(b.lo.y - a.hi.y, a.lo.y - b.hi.y);
      EXPECT_GE(std::max(gapX, gapY), uvGutter - 1e-12) << i << " vs " << j;
    }
  }
  // Not wasteful: the charts fill a reasonable share of the square.
  double area = 0;
  for (const ChartSize& c : charts) area += c.width * c.height;
  EXPECT_GT(area / (layout.sideMetres * layout.sideMetres), 0.15);
}

TEST(ChartLayout, RotatedChartsAreTurnedNotMirrored) {
  const ChartLayout layout = layoutCharts({{1, 3}}, 0.1);
  const ChartPlacement& c = layout.charts[0];
  ASSERT_TRUE(c.rotated);
  const glm::vec2 o = chartPointToUV(c, 0, 0), s = chartPointToUV(c, 1, 0), t = chartPointToUV(c, 0, 3);
  const glm::vec2 u = s - o, v = t - o;
  EXPECT_GT(u.x * v.y - u.y * v.x, 0.0f);  // same orientation as the (s, t) frame
  EXPECT_NEAR(glm::length(u) * layout.sideMetres, 1.0, 1e-5);
  EXPECT_NEAR(glm::length(v) * layout.sideMetres, 3.0, 1e-5);
}

TEST(BoxMesh, FacesAreFlatOutwardAndSkippedWhenMaskedOrEmpty) {
  const MeshData box = buildBoxMesh({2, 1, 0.5f}, kAllFaces, LightmapUV::atDensity(6));
  EXPECT_EQ(box.vertexCount(), 24u);
  EXPECT_EQ(box.triangleCount(), 12u);
  for (size_t t = 0; t < box.triangleCount(); ++t) {
    const glm::vec3 a = box.positions[box.indices[3 * t]], b = box.positions[box.indices[3 * t + 1]],
                    c = box.positions[box.indices[3 * t + 2]];
    const glm::vec3 n = box.normals[box.indices[3 * t]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), n), 0.0f) << "triangle " << t << " winds inward";
    EXPECT_GT(glm::dot((a + b + c) / 3.0f, n), 0.0f) << "normal points inward";
  }
  EXPECT_EQ(buildBoxMesh({2, 1, 0.5f}, kNoBottom, LightmapUV::none()).triangleCount(), 10u);
  // A zero-height box keeps only its top and bottom: the four sides have no area.
  EXPECT_EQ(buildBoxMesh({40, 0, 40}, kAllFaces, LightmapUV::atDensity(6)).triangleCount(), 4u);
  EXPECT_EQ(buildBoxMesh({40, 0, 40}, kFacePosY, LightmapUV::atDensity(6)).triangleCount(), 2u);
  EXPECT_TRUE(buildBoxMesh({1, 1, 1}, kAllFaces, LightmapUV::none()).uv1.empty());
}

TEST(SphereMesh, VerticesLieOnTheSphereAndWindOutward) {
  const MeshData sphere = buildSphereMesh(0.6f, 6, LightmapUV::atDensity(6));
  EXPECT_EQ(sphere.triangleCount(), 6u * 2u * 36u);
  for (size_t i = 0; i < sphere.vertexCount(); ++i) {
    EXPECT_NEAR(glm::length(sphere.positions[i]), 0.6f, 1e-5f);
    EXPECT_NEAR(glm::dot(sphere.normals[i], glm::normalize(sphere.positions[i])), 1.0f, 1e-5f);
    EXPECT_TRUE(sphere.uv1[i].x >= 0 && sphere.uv1[i].x <= 1 && sphere.uv1[i].y >= 0 && sphere.uv1[i].y <= 1);
  }
  for (size_t t = 0; t < sphere.triangleCount(); ++t) {
    const glm::vec3 a = sphere.positions[sphere.indices[3 * t]], b = sphere.positions[sphere.indices[3 * t + 1]],
                    c = sphere.positions[sphere.indices[3 * t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f);
  }
}

TEST(Courtyard, SkinRadiiHitTheEndsAndMiddleOfTheCurvatureRange) {
  EXPECT_NEAR(skinSphereRadiusMetres(1.0f), 0.02f, 1e-6f);
  EXPECT_NEAR(skinSphereRadiusMetres(0.0f), 0.16f, 1e-6f);
  EXPECT_NEAR(skinSphereRadiusMetres(0.5f), 0.01f / 0.28125f, 1e-6f);  // 1/r = 0.28125 per cm
}

TEST(Courtyard, BuildsTheSameSceneEveryTime) {
  const SampleScene a = buildCourtyard(), b = buildCourtyard();
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    EXPECT_EQ(a.meshes[i].data.positions, b.meshes[i].data.positions);
    EXPECT_EQ(a.meshes[i].data.uv1, b.meshes[i].data.uv1);
  }
}

}  // namespace
}  // namespace glim::sample
