// Every static mesh of the courtyard (plain and Draco variants) carries
// TEXCOORD_1 in [0,1]^2 whose charts never share a texel, with a uniform
// texel density and gutters of at least ~2 texels at the scene's density.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "tests/samples/generated_sample.h"
#include "tests/samples/uv_raster.h"

namespace glim::sample::test {
namespace {

std::set<int> staticMeshes(const tinygltf::Model& model) {
  std::set<int> meshes;
  const std::vector<bool> dynamic = dynamicNodes(model);
  for (size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].mesh >= 0 && !dynamic[i]) meshes.insert(model.nodes[i].mesh);
  return meshes;
}

double texelsPerMeter(const tinygltf::Model& model) {
  return glimExtras(model.scenes.at(0).extras).Get("texelsPerMeter").GetNumberAsDouble();
}

double triangleArea(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}
double triangleArea(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const glm::dvec2 u = b - a, v = c - a;
  return 0.5 * std::abs(u.x * v.y - u.y * v.x);
}

struct LightmappedPrimitive {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uv1;
  std::vector<uint32_t> indices;
};

std::vector<LightmappedPrimitive> lightmappedPrimitives(const tinygltf::Model& model) {
  std::vector<LightmappedPrimitive> out;
  for (int m : staticMeshes(model)) {
    const tinygltf::Mesh& mesh = model.meshes[static_cast<size_t>(m)];
    for (const tinygltf::Primitive& p : mesh.primitives) {
      if (!p.attributes.count("TEXCOORD_1")) continue;
      out.push_back({mesh.name, readVec3(model, p.attributes.at("POSITION")), readVec3(model, p.attributes.at("NORMAL")),
                     readVec2(model, p.attributes.at("TEXCOORD_1")), readIndices(model, p.indices)});
    }
  }
  return out;
}

class LightmapUV : public ::testing::TestWithParam<bool> {  // param: Draco variant
 protected:
  void SetUp() override {
    const GeneratedCourtyard& s = generatedCourtyard();
    ASSERT_TRUE(s.error.empty()) << s.error;
    model = GetParam() ? &s.draco : &s.plain;
  }
  std::vector<LightmappedPrimitive> primitives() const { return lightmappedPrimitives(*model); }

  const tinygltf::Model* model = nullptr;
};

TEST_P(LightmapUV, EveryStaticMeshHasThem) {
  const std::set<int> meshes = staticMeshes(*model);
  EXPECT_GE(meshes.size(), 8u);  // ground, wall pieces, roof, columns, panel, ...
  for (int m : meshes) {
    for (const tinygltf::Primitive& p : model->meshes[static_cast<size_t>(m)].primitives) {
      EXPECT_TRUE(p.attributes.count("TEXCOORD_1")) << model->meshes[static_cast<size_t>(m)].name;
    }
  }
}

TEST_P(LightmapUV, LieInTheUnitSquare) {
  for (const LightmappedPrimitive& p : primitives()) {
    for (const glm::vec2& uv : p.uv1) {
      ASSERT_TRUE(uv.x >= 0.0f && uv.x <= 1.0f && uv.y >= 0.0f && uv.y <= 1.0f)
          << p.name << ": (" << uv.x << ", " << uv.y << ")";
    }
  }
}

TEST_P(LightmapUV, ChartsNeverShareATexelAt512) {
  for (const LightmappedPrimitive& p : primitives()) {
    const std::vector<int> charts = chartPerTriangle(p.indices, p.positions.size());
    const ChartRaster raster = rasterizeCharts(p.uv1, p.indices, charts, 512);
    EXPECT_TRUE(raster.conflicts.empty()) << p.name << ": " << raster.conflicts.size() << " shared texels, first "
                                          << raster.conflicts.front();
    // Triangles of a chart never fold over each other either (no flipped UV triangles).
    size_t flipped = 0;
    for (size_t t = 0; t < charts.size(); ++t) {
      const glm::dvec2 a = p.uv1[p.indices[3 * t]], b = p.uv1[p.indices[3 * t + 1]], c = p.uv1[p.indices[3 * t + 2]];
      const glm::dvec2 u = b - a, v = c - a;
      if (u.x * v.y - u.y * v.x <= 0.0) ++flipped;
    }
    EXPECT_EQ(flipped, 0u) << p.name;
  }
}

TEST_P(LightmapUV, GuttersHoldAtTheScenesTexelDensity) {
  const double tpm = texelsPerMeter(*model);
  for (const LightmappedPrimitive& p : primitives()) {
    double world = 0.0, uv = 0.0;
    for (size_t i = 0; i < p.indices.size(); i += 3) {
      world += triangleArea(glm::dvec3(p.positions[p.indices[i]]), glm::dvec3(p.positions[p.indices[i + 1]]),
                            glm::dvec3(p.positions[p.indices[i + 2]]));
      uv += triangleArea(glm::dvec2(p.uv1[p.indices[i]]), glm::dvec2(p.uv1[p.indices[i + 1]]),
                         glm::dvec2(p.uv1[p.indices[i + 2]]));
    }
    // The lightmap resolution this mesh gets when packed at the scene's density.
    const int resolution = static_cast<int>(std::ceil(std::sqrt(world / uv) * tpm));
    const std::vector<int> charts = chartPerTriangle(p.indices, p.positions.size());
    const ChartRaster raster = rasterizeCharts(p.uv1, p.indices, charts, resolution);
    EXPECT_TRUE(raster.conflicts.empty()) << p.name << " at " << resolution << "^2";
    const std::vector<std::string> touching = touchingCharts(raster);
    EXPECT_TRUE(touching.empty()) << p.name << " at " << resolution << "^2: " << touching.front();
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, LightmapUV, ::testing::Values(false, true),
                         [](const auto& param) { return param.param ? "Draco" : "Plain"; });

// Plain variant only: Draco's quantised UVs perturb the ratios.
TEST(LightmapUVPlain, FlatMeshesHaveUniformTexelDensity) {
  const GeneratedCourtyard& s = generatedCourtyard();
  ASSERT_TRUE(s.error.empty()) << s.error;
  size_t checked = 0;
  for (const LightmappedPrimitive& p : lightmappedPrimitives(s.plain)) {
    std::vector<double> ratios;
    bool flat = true;
    for (size_t i = 0; i < p.indices.size() && flat; i += 3) {
      const uint32_t a = p.indices[i], b = p.indices[i + 1], c = p.indices[i + 2];
      flat = p.normals[a] == p.normals[b] && p.normals[a] == p.normals[c];
      ratios.push_back(triangleArea(glm::dvec2(p.uv1[a]), glm::dvec2(p.uv1[b]), glm::dvec2(p.uv1[c])) /
                       triangleArea(glm::dvec3(p.positions[a]), glm::dvec3(p.positions[b]), glm::dvec3(p.positions[c])));
    }
    if (!flat) continue;  // spheres: equal-angle charts, nearly but not exactly uniform
    ++checked;
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    EXPECT_LT(*hi / *lo, 1.001) << p.name;
  }
  EXPECT_GE(checked, 10u);
}

}  // namespace
}  // namespace glim::sample::test
