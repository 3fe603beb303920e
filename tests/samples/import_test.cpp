// The importer reads both courtyard files into the same cook::Scene shape:
// the instance, triangle, light, camera and skin counts the generator built,
// and the curvature the cooker derives from the skin spheres lands at the
// ends and the middle of the skin range.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cooker/import/import.h"
#include "cooker/skin/mesh_curvature.h"
#include "samples/make_sample/courtyard.h"
#include "tests/samples/generated_sample.h"

namespace glim::sample::test {
namespace {

struct Expected {
  size_t instances = 0, dynamic = 0, triangles = 0;
};

// Walks the node tree as the importer does: children of a dynamic node are dynamic.
Expected expectedCounts() {
  const SampleScene s = buildCourtyard();
  Expected e;
  std::vector<std::pair<int, bool>> stack;
  for (int root : s.roots) stack.emplace_back(root, false);
  while (!stack.empty()) {
    const auto [index, parentDynamic] = stack.back();
    stack.pop_back();
    const SampleNode& n = s.nodes[static_cast<size_t>(index)];
    const bool dynamic = parentDynamic || n.dynamic;
    for (int child : n.children) stack.emplace_back(child, dynamic);
    if (n.mesh < 0) continue;
    ++e.instances;
    e.dynamic += dynamic ? 1 : 0;
    e.triangles += s.meshes[static_cast<size_t>(n.mesh)].data.triangleCount();
  }
  return e;
}

size_t instanceTriangles(const cook::Scene& scene) {
  size_t total = 0;
  for (const cook::Instance& i : scene.instances) {
    for (const cook::Primitive& p : scene.meshes.at(static_cast<size_t>(i.mesh)).primitives) total += p.triangleCount();
  }
  return total;
}

class CourtyardImport : public ::testing::TestWithParam<const char*> {};

TEST_P(CourtyardImport, MatchesWhatTheGeneratorBuilt) {
  const GeneratedCourtyard& g = generatedCourtyard();
  ASSERT_TRUE(g.error.empty()) << g.error;
  auto scene = cook::importScene((g.dir / GetParam()).string());
  ASSERT_TRUE(scene.ok()) << scene.message();
  for (const std::string& w : scene->warnings) ADD_FAILURE() << "warning: " << w;

  const Expected e = expectedCounts();
  EXPECT_EQ(scene->instances.size(), e.instances);
  EXPECT_EQ(instanceTriangles(*scene), e.triangles);
  EXPECT_EQ(scene->stats.degenerateTrianglesDropped, 0u);
  size_t dynamic = 0, lightmapped = 0;
  for (const cook::Instance& i : scene->instances) {
    dynamic += i.dynamic ? 1 : 0;
    lightmapped += i.lightmapped ? 1 : 0;
  }
  EXPECT_EQ(dynamic, e.dynamic);
  EXPECT_EQ(lightmapped, e.instances - e.dynamic) << "every static instance is lightmapped";

  ASSERT_NE(scene->sun(), nullptr);
  EXPECT_EQ(scene->shapeLights.size(), 3u);
  EXPECT_EQ(scene->sky.type, cook::SkyType::Gradient);
  ASSERT_TRUE(scene->texelsPerMeter.has_value());
  EXPECT_EQ(scene->probeVolumes.size(), 1u);
  EXPECT_EQ(scene->cameras.size(), 4u);
  EXPECT_EQ(std::count_if(scene->materials.begin(), scene->materials.end(),
                          [](const cook::Material& m) { return m.skin.has_value(); }),
            1);
}

INSTANTIATE_TEST_SUITE_P(Variants, CourtyardImport, ::testing::Values("courtyard.gltf", "courtyard-draco.gltf"),
                         [](const auto& param) {
                           return std::string(param.param).find("draco") != std::string::npos ? "Draco" : "Plain";
                         });

TEST(CourtyardImport, BothVariantsHaveTheSameTrianglesPerMesh) {
  const GeneratedCourtyard& g = generatedCourtyard();
  ASSERT_TRUE(g.error.empty()) << g.error;
  auto plain = cook::importScene((g.dir / "courtyard.gltf").string());
  auto draco = cook::importScene((g.dir / "courtyard-draco.gltf").string());
  ASSERT_TRUE(plain.ok()) << plain.message();
  ASSERT_TRUE(draco.ok()) << draco.message();
  ASSERT_EQ(plain->meshes.size(), draco->meshes.size());
  for (size_t m = 0; m < plain->meshes.size(); ++m) {
    ASSERT_EQ(plain->meshes[m].primitives.size(), draco->meshes[m].primitives.size());
    for (size_t p = 0; p < plain->meshes[m].primitives.size(); ++p) {
      EXPECT_EQ(plain->meshes[m].primitives[p].triangleCount(), draco->meshes[m].primitives[p].triangleCount())
          << plain->meshes[m].name;
      EXPECT_TRUE(draco->meshes[m].primitives[p].draco);
    }
  }
  EXPECT_EQ(draco->stats.dracoPrimitives, draco->meshes.size());
  EXPECT_EQ(plain->stats.dracoPrimitives, 0u);
}

TEST(CourtyardImport, SkinSpheresCoverTheCurvatureRange) {
  const GeneratedCourtyard& g = generatedCourtyard();
  ASSERT_TRUE(g.error.empty()) << g.error;
  auto scene = cook::importScene((g.dir / "courtyard.gltf").string());
  ASSERT_TRUE(scene.ok()) << scene.message();
  std::vector<double> meanC;
  for (const cook::Instance& i : scene->instances) {
    const cook::Primitive& p = scene->meshes.at(static_cast<size_t>(i.mesh)).primitives.at(0);
    if (p.material < 0 || !scene->materials[static_cast<size_t>(p.material)].skin) continue;
    auto c = cook::skin::computeSkinCurvature(p, *scene->materials[static_cast<size_t>(p.material)].skin, i.name);
    ASSERT_TRUE(c.ok()) << c.message();
    meanC.push_back(std::accumulate(c->begin(), c->end(), 0.0) / double(c->size()));
  }
  ASSERT_EQ(meanC.size(), kSkinCurvatures.size());
  std::sort(meanC.begin(), meanC.end());
  for (double c : meanC) std::printf("skin sphere mean curvature parameter c = %.3f\n", c);
  EXPECT_NEAR(meanC.front(), 0.0, 0.05);
  EXPECT_NEAR(meanC.back(), 1.0, 0.05);
  EXPECT_NEAR(meanC[meanC.size() / 2], 0.5, 0.05);
}

}  // namespace
}  // namespace glim::sample::test
