// Per-vertex mean curvature from a mesh: known shapes, seams, degenerate input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "cooker/import/import.h"
#include "cooker/skin/mesh_curvature.h"

namespace glim::cook::skin {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A latitude/longitude sphere with the seam and pole vertices duplicated, as
// exporters write them (each ring has segments + 1 vertices).
Primitive uvSphere(float radius, int segments, int rings, bool withNormals) {
  Primitive p;
  for (int j = 0; j <= rings; ++j) {
    const float theta = kPi * j / rings;
    for (int i = 0; i <= segments; ++i) {
      const float phi = 2.0f * kPi * i / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      p.positions.push_back(radius * n);
      if (withNormals) p.normals.push_back(n);
    }
  }
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
      // Counter-clockwise seen from outside, as glTF front faces.
      if (j != 0) p.indices.insert(p.indices.end(), {a, b, c});
      if (j != rings - 1) p.indices.insert(p.indices.end(), {b, d, c});
    }
  }
  return p;
}

// An open cylinder around y, cells `circumferential x axial`, seam duplicated.
Primitive cylinder(float radius, float height, int segments, int stacks) {
  Primitive p;
  for (int j = 0; j <= stacks; ++j) {
    for (int i = 0; i <= segments; ++i) {
      const float phi = 2.0f * kPi * i / segments;
      const glm::vec3 n(std::cos(phi), 0.0f, std::sin(phi));
      p.positions.push_back(radius * n + glm::vec3(0.0f, height * j / stacks, 0.0f));
      p.normals.push_back(n);
    }
  }
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
      p.indices.insert(p.indices.end(), {a, b, c, b, d, c});
    }
  }
  return p;
}

Primitive plane(int n, bool jitter) {
  Primitive p;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float dx = jitter ? 0.3f * std::sin(float(i * 7 + j * 13)) / n : 0.0f;
      const float dz = jitter ? 0.3f * std::cos(float(i * 11 + j * 5)) / n : 0.0f;
      p.positions.push_back({float(i) / n + dx, 0.0f, float(j) / n + dz});
      p.normals.push_back({0.0f, 1.0f, 0.0f});
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
    }
  }
  return p;
}

TEST(SkinCurvature, SphereWithNormalsIsOneOverRadius) {
  for (float radius : {0.004f, 0.1f, 2.0f}) {
    const auto h = estimateMeshCurvature(uvSphere(radius, 48, 24, true), "sphere");
    ASSERT_TRUE(h.ok()) << h.message();
    for (float k : h->meanCurvature) EXPECT_NEAR(k * radius, 1.0f, 0.03f) << "R " << radius;
    EXPECT_EQ(h->weldedVertexCount, size_t(48 * 23 + 2));  // seam and poles welded
    EXPECT_EQ(h->isolatedVertexCount, 0u);
  }
}

TEST(SkinCurvature, SphereWithoutNormalsUsesWeldedFaceNormals) {
  // No normals in the file: area-weighted face normals across the welded seam.
  const float radius = 0.05f;
  const auto h = estimateMeshCurvature(uvSphere(radius, 64, 32, false), "sphere");
  ASSERT_TRUE(h.ok()) << h.message();
  double mean = 0.0;
  for (float k : h->meanCurvature) {
    EXPECT_NEAR(k * radius, 1.0f, 0.05f);
    mean += k;
  }
  mean /= double(h->meanCurvature.size());
  EXPECT_NEAR(mean * radius, 1.0, 0.03);
}

TEST(SkinCurvature, CylinderIsHalfOverRadius) {
  // Cells deliberately not square: the quadratic-form fit must not depend on edge directions.
  const float radius = 0.2f;
  const auto h = estimateMeshCurvature(cylinder(radius, 1.0f, 64, 9), "cylinder");
  ASSERT_TRUE(h.ok()) << h.message();
  for (float k : h->meanCurvature) EXPECT_NEAR(k * 2.0f * radius, 1.0f, 0.03f);
}

TEST(SkinCurvature, PlaneIsFlat) {
  for (bool jitter : {false, true}) {
    const auto h = estimateMeshCurvature(plane(12, jitter), "plane");
    ASSERT_TRUE(h.ok()) << h.message();
    for (float k : h->meanCurvature) EXPECT_NEAR(k, 0.0f, 1e-5f);
  }
}

TEST(SkinCurvature, DegenerateInputGivesNoNaN) {
  Primitive p = uvSphere(0.1f, 16, 8, true);
  const uint32_t base = uint32_t(p.positions.size());
  // A zero-length edge (duplicate position), a zero-area sliver, a NaN normal,
  // a zero normal, and two vertices no triangle uses.
  p.positions.insert(p.positions.end(), {{1, 1, 1}, {1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {9, 9, 9}, {8, 8, 8}});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  p.normals.insert(p.normals.end(), {{0, 1, 0}, {nan, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}});
  p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base + 1, base + 2, base + 3});
  const auto h = estimateMeshCurvature(p, "broken");
  ASSERT_TRUE(h.ok()) << h.message();
  for (float k : h->meanCurvature) EXPECT_TRUE(std::isfinite(k));
  EXPECT_EQ(h->meanCurvature[base + 4], 0.0f);
  EXPECT_GE(h->isolatedVertexCount, 2u);
  const auto c = computeSkinCurvature(p, SkinParams{}, "broken");
  ASSERT_TRUE(c.ok());
  for (float v : *c) EXPECT_TRUE(v >= 0.0f && v <= 1.0f);

  EXPECT_TRUE(estimateMeshCurvature(Primitive{}, "empty")->meanCurvature.empty());
}

TEST(SkinCurvature, BadInputIsAnErrorNamingTheElement) {
  Primitive p = plane(2, false);
  p.indices[4] = 99;
  auto r = estimateMeshCurvature(p, "Head.glb: mesh 0 primitive 1");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("Head.glb: mesh 0 primitive 1: index 4 (99) out of range"), std::string::npos) << r.message();

  p = plane(2, false);
  p.normals.pop_back();
  r = estimateMeshCurvature(p, "m");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("normals"), std::string::npos);

  p = plane(2, false);
  p.indices.pop_back();
  EXPECT_FALSE(estimateMeshCurvature(p, "m").ok());

  p = plane(2, false);
  p.positions[3].y = std::numeric_limits<float>::infinity();
  r = estimateMeshCurvature(p, "m");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("position 3"), std::string::npos);
}

TEST(SkinCurvature, MapsToTheSkinParameter) {
  // 1/r [1/mm] = |H| [1/m] * scale / 1000; c = (1/r - 1/16) / (1/2 - 1/16).
  EXPECT_NEAR(skinCurvatureParameter(1000.0f / 16.0f, 1.0f), 0.0f, 1e-6f);
  EXPECT_NEAR(skinCurvatureParameter(500.0f, 1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(skinCurvatureParameter(250.0f, 1.0f), (0.25f - 0.0625f) / 0.4375f, 1e-6f);
  EXPECT_NEAR(skinCurvatureParameter(125.0f, 2.0f), (0.25f - 0.0625f) / 0.4375f, 1e-6f);
  EXPECT_EQ(skinCurvatureParameter(-250.0f, 1.0f), skinCurvatureParameter(250.0f, 1.0f));
  EXPECT_EQ(skinCurvatureParameter(1e6f, 1.0f), 1.0f);
  EXPECT_EQ(skinCurvatureParameter(10.0f, 1.0f), 0.0f);  // a head-sized sphere: Lambert-like
  EXPECT_EQ(skinCurvatureParameter(std::numeric_limits<float>::quiet_NaN(), 1.0f), 0.0f);
  EXPECT_EQ(skinCurvatureParameter(std::numeric_limits<float>::infinity(), 1.0f), 0.0f);

  // A 4 mm sphere through the whole path.
  const auto c = computeSkinCurvature(uvSphere(0.004f, 32, 16, true), SkinParams{1.0f}, "sphere");
  ASSERT_TRUE(c.ok());
  for (float v : *c) EXPECT_NEAR(v, (0.25f - 0.0625f) / 0.4375f, 0.02f);
}

TEST(SkinCurvature, SmoothingKeepsConstantFieldsAndCalmsNoise) {
  CurvatureOptions smooth;
  smooth.smoothingPasses = 8;
  const float radius = 0.1f;
  const auto exact = estimateMeshCurvature(uvSphere(radius, 48, 24, true), "sphere", smooth);
  ASSERT_TRUE(exact.ok());
  for (float k : exact->meanCurvature) EXPECT_NEAR(k * radius, 1.0f, 0.03f);
  // Deterministic pseudo-random normal noise of ~3 degrees.
  Primitive noisy = uvSphere(radius, 48, 24, true);
  for (size_t i = 0; i < noisy.normals.size(); ++i) {
    const glm::vec3 jitter(std::sin(i * 12.9898f), std::sin(i * 78.233f), std::sin(i * 37.719f));
    noisy.normals[i] = glm::normalize(noisy.normals[i] + 0.05f * jitter);
  }
  auto spread = [&](int passes) {
    CurvatureOptions o;
    o.smoothingPasses = passes;
    const auto h = estimateMeshCurvature(noisy, "noisy sphere", o);
    double sum = 0.0, sum2 = 0.0;
    for (float k : h->meanCurvature) {
      sum += k * radius;
      sum2 += double(k * radius) * (k * radius);
    }
    const double n = double(h->meanCurvature.size());
    return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  };
  EXPECT_LT(spread(8), 0.5 * spread(0));
}

TEST(SkinCurvature, LeePerrySmithHeadScan) {
  const std::string path = GLIM_SHARED_DIR "/assets/LeePerrySmith/LeePerrySmith.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "asset not present: " << path;
  ImportOptions options;
  options.loadImages = false;
  const Result<Scene> scene = importScene(path, options);
  ASSERT_TRUE(scene.ok()) << scene.message();
  ASSERT_FALSE(scene->meshes.empty());
  ASSERT_FALSE(scene->meshes[0].primitives.empty());
  const Primitive& prim = scene->meshes[0].primitives[0];
  const auto h = estimateMeshCurvature(prim, "LeePerrySmith.glb: mesh 0 primitive 0");
  ASSERT_TRUE(h.ok()) << h.message();
  ASSERT_EQ(h->meanCurvature.size(), prim.positions.size());
  for (float k : h->meanCurvature) ASSERT_TRUE(std::isfinite(k));

  // The back of the head (the rear quarter of its depth, sparsely meshed) is
  // sphere-like: convex, with H x half-width near 1. The face (front half,
  // densely meshed around eyes, nose and lips) is far more curved.
  const glm::vec3 lo = prim.bounds.min, hi = prim.bounds.max;
  const float halfWidth = 0.5f * (hi.x - lo.x);
  std::vector<float> back, front;
  for (size_t i = 0; i < prim.positions.size(); ++i) {
    const float depth = (prim.positions[i].z - lo.z) / (hi.z - lo.z);
    if (depth < 0.25f) back.push_back(h->meanCurvature[i]);
    if (depth > 0.5f) front.push_back(std::abs(h->meanCurvature[i]));
  }
  ASSERT_GT(back.size(), 100u);
  ASSERT_GT(front.size(), 1000u);
  std::sort(back.begin(), back.end());
  std::sort(front.begin(), front.end());
  const float backMedian = back[back.size() / 2], frontMedian = front[front.size() / 2];
  std::printf("LeePerrySmith: %zu vertices, %zu welded, half-width %.3g; median H back %.3g, "
              "median |H| front %.3g (1/file unit)\n",
              prim.positions.size(), h->weldedVertexCount, halfWidth, backMedian, frontMedian);
  EXPECT_GT(backMedian * halfWidth, 0.5f);
  EXPECT_LT(backMedian * halfWidth, 4.0f);
  EXPECT_GT(frontMedian, 4.0f * backMedian);
}

}  // namespace
}  // namespace glim::cook::skin
