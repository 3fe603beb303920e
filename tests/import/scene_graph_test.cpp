// The node hierarchy flattened to world space: instancing, transforms,
// punctual lights with world position and direction.
#include <glm/gtc/matrix_transform.hpp>

#include "tests/import/import_test_util.h"

namespace glim::test {
namespace {

constexpr float kEps = 1e-5f;

void expectNear(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, kEps);
  EXPECT_NEAR(a.y, b.y, kEps);
  EXPECT_NEAR(a.z, b.z, kEps);
}

TEST(SceneGraph, OneMeshTwoNodesIsOneMeshTwoInstances) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["nodes"] = json::parse(R"([{"name": "a", "mesh": 0}, {"name": "b", "mesh": 0, "translation": [5, 0, 0]}])");
  q.doc["scenes"][0]["nodes"] = {0, 1};
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->meshes.size(), 1u);
  ASSERT_EQ(s->instances.size(), 2u);
  EXPECT_EQ(s->instances[0].mesh, 0);
  EXPECT_EQ(s->instances[1].mesh, 0);
  EXPECT_EQ(s->instances[0].name, "a");
  EXPECT_EQ(s->instances[1].node, 1);
  expectNear(glm::vec3(s->instances[1].transform[3]), {5, 0, 0});
  EXPECT_TRUE(s->instances[0].lightmapped && s->instances[1].lightmapped);
}

TEST(SceneGraph, HierarchyTransformsCompose) {
  TempDir dir;
  auto q = makeQuad();
  // parent: translate (10,0,0), rotate 90 deg about +Y; child: scale 2, translate (1,0,0) (as a matrix).
  q.doc["nodes"] = json::parse(R"([
      {"translation": [10, 0, 0], "rotation": [0, 0.70710678, 0, 0.70710678], "children": [1]},
      {"mesh": 0, "matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 1,0,0,1]}])");
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->instances.size(), 1u);
  const glm::mat4& w = s->instances[0].transform;
  // Local point (1,0,0): child -> (3,0,0); rotate +90 about Y -> (0,0,-3); translate -> (10,0,-3).
  expectNear(glm::vec3(w * glm::vec4(1, 0, 0, 1)), {10, 0, -3});
  expectNear(glm::vec3(w * glm::vec4(0, 1, 0, 1)), {10, 2, -1});
}

TEST(SceneGraph, NoScenesMeansEveryRootNode) {
  TempDir dir;
  auto q = makeQuad();
  q.doc.erase("scenes");
  q.doc.erase("scene");
  q.doc["nodes"] = json::parse(R"([{"mesh": 0, "children": [1]}, {"mesh": 0}, {"mesh": 0}])");
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->instances.size(), 3u);
}

TEST(SceneGraph, PunctualLightsInWorldSpace) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["extensionsUsed"] = {"KHR_lights_punctual"};
  q.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::parse(R"([
      {"name": "sun", "type": "directional", "color": [1, 0.9, 0.8], "intensity": 3.5},
      {"type": "point", "intensity": 20, "range": 8},
      {"type": "spot", "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}}])");
  // The sun node tilts -90 deg about X: local -Z becomes world -Y (light travels down).
  q.doc["nodes"] = json::parse(R"([{"mesh": 0},
      {"rotation": [-0.70710678, 0, 0, 0.70710678], "extensions": {"KHR_lights_punctual": {"light": 0}}},
      {"translation": [1, 2, 3], "children": [3]},
      {"translation": [0, 1, 0], "extensions": {"KHR_lights_punctual": {"light": 1}}},
      {"name": "spotty", "translation": [0, 4, 0], "extensions": {"KHR_lights_punctual": {"light": 2}}}])");
  q.doc["scenes"][0]["nodes"] = {0, 1, 2, 4};
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->lights.size(), 3u);
  const cook::PunctualLight* sun = s->sun();
  ASSERT_NE(sun, nullptr);
  EXPECT_EQ(sun->name, "sun");
  EXPECT_FLOAT_EQ(sun->intensity, 3.5f);
  expectNear(sun->color, {1, 0.9f, 0.8f});
  expectNear(sun->direction, {0, -1, 0});
  const auto& point = s->lights[1];
  EXPECT_EQ(point.type, cook::PunctualType::Point);
  expectNear(point.position, {1, 3, 3});
  EXPECT_FLOAT_EQ(point.range, 8.0f);
  const auto& spot = s->lights[2];
  EXPECT_EQ(spot.type, cook::PunctualType::Spot);
  EXPECT_EQ(spot.name, "spotty");  // unnamed light: named by its node
  EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
  EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.6f);
  expectNear(spot.direction, {0, 0, -1});
}

TEST(SceneGraph, BadLightsAndNodesAreErrors) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = 4;
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("quad.gltf: /nodes/0/extensions/KHR_lights_punctual/light"), std::string::npos) << s.message();

  q = makeQuad();
  q.doc["nodes"][0]["translation"] = {1, 2};
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("quad.gltf: node 0 translation"), std::string::npos) << s.message();

  q = makeQuad();
  q.doc["nodes"][0]["children"] = {9};
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("quad.gltf: node 9"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace glim::test
