// The courtyard holds what the bake and the runtime are exercised with:
// named cameras, a low sun, a gradient sky, shape lights under the arcade,
// dynamic objects in sun and shade (among them the figure, crates and
// signpost the plaza camera shows the shadow tiers with), skin spheres
// spanning the curvature range, a metallic yellow panel.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "tests/samples/generated_sample.h"

namespace glim::sample::test {
namespace {

class CourtyardContent : public ::testing::Test {
 protected:
  void SetUp() override {
    const GeneratedCourtyard& s = generatedCourtyard();
    ASSERT_TRUE(s.error.empty()) << s.error;
    model = &s.plain;
    world = worldTransforms(*model);
  }

  int nodeNamed(const std::string& name) const {
    for (size_t i = 0; i < model->nodes.size(); ++i) if (model->nodes[i].name == name) return static_cast<int>(i);
    return -1;
  }
  glm::vec3 position(int node) const { return glm::vec3(world[static_cast<size_t>(node)][3]); }

  // World-space bounds of a node's mesh, from the POSITION accessor's min/max.
  void meshBounds(int node, glm::vec3* lo, glm::vec3* hi) const {
    const tinygltf::Mesh& mesh = model->meshes.at(static_cast<size_t>(model->nodes[static_cast<size_t>(node)].mesh));
    *lo = glm::vec3(1e30f);
    *hi = glm::vec3(-1e30f);
    for (const glm::vec3& p : readVec3(*model, mesh.primitives[0].attributes.at("POSITION"))) {
      const glm::vec3 w(world[static_cast<size_t>(node)] * glm::vec4(p, 1.0f));
      *lo = glm::min(*lo, w);
      *hi = glm::max(*hi, w);
    }
  }

  // Under one of the roof slabs (nodes "arcade_roof_*").
  bool underArcadeRoof(const glm::vec3& p) const {
    bool anyRoof = false;
    for (size_t i = 0; i < model->nodes.size(); ++i) {
      if (model->nodes[i].name.rfind("arcade_roof", 0) != 0 || model->nodes[i].mesh < 0) continue;
      anyRoof = true;
      glm::vec3 lo, hi;
      meshBounds(static_cast<int>(i), &lo, &hi);
      if (p.x > lo.x && p.x < hi.x && p.z > lo.z && p.z < hi.z && p.y < lo.y) return true;
    }
    EXPECT_TRUE(anyRoof) << "no arcade_roof nodes";
    return false;
  }

  const tinygltf::Model* model = nullptr;
  std::vector<glm::mat4> world;
};

std::vector<float> numbers(const tinygltf::Value& v) {
  std::vector<float> out;
  if (!v.IsArray()) return out;
  for (size_t i = 0; i < v.ArrayLen(); ++i) {
    if (v.Get(static_cast<int>(i)).IsNumber()) out.push_back(static_cast<float>(v.Get(static_cast<int>(i)).GetNumberAsDouble()));
  }
  return out;
}

TEST_F(CourtyardContent, HasFourNamedCamerasOnNodes) {
  std::set<std::string> names;
  for (const tinygltf::Node& n : model->nodes) {
    if (n.camera >= 0) names.insert(model->cameras.at(static_cast<size_t>(n.camera)).name);
  }
  EXPECT_EQ(names, (std::set<std::string>{"overview", "arcade", "skin", "plaza"}));
  for (const tinygltf::Camera& c : model->cameras) {
    EXPECT_EQ(c.type, "perspective");
    EXPECT_GT(c.perspective.yfov, 0.1);
    EXPECT_GT(c.perspective.znear, 0.0);
  }
  // The arcade camera stands under the roof, where only bounce light reaches.
  EXPECT_TRUE(underArcadeRoof(position(nodeNamed("arcade"))));
}

TEST_F(CourtyardContent, GroundIsAboutFortyMetresSquare) {
  glm::vec3 lo, hi;
  const int ground = nodeNamed("ground");
  ASSERT_GE(ground, 0);
  meshBounds(ground, &lo, &hi);
  EXPECT_NEAR(hi.x - lo.x, 40.0f, 2.0f);
  EXPECT_NEAR(hi.z - lo.z, 40.0f, 2.0f);
  EXPECT_NEAR(hi.y, 0.0f, 1e-6f);
}

TEST_F(CourtyardContent, SunIsOneLowDirectionalLight) {
  ASSERT_EQ(model->lights.size(), 1u);
  const tinygltf::Light& sun = model->lights[0];
  EXPECT_EQ(sun.type, "directional");
  EXPECT_GT(sun.intensity, 1.0);  // irradiance, well above the sky's
  int sunNode = -1;
  for (size_t i = 0; i < model->nodes.size(); ++i) {
    auto it = model->nodes[i].extensions.find("KHR_lights_punctual");
    if (it != model->nodes[i].extensions.end() && it->second.Get("light").GetNumberAsInt() == 0) sunNode = static_cast<int>(i);
  }
  ASSERT_GE(sunNode, 0);
  const glm::vec3 travel = glm::normalize(glm::mat3(world[static_cast<size_t>(sunNode)]) * glm::vec3(0, 0, -1));
  const float elevation = std::asin(-travel.y);
  // Long shadows: between 10 and 35 degrees above the horizon (shadow >= 1.4x height).
  EXPECT_GT(elevation, glm::radians(10.0f));
  EXPECT_LT(elevation, glm::radians(35.0f));
  // It comes from behind the arcade (the north, -Z), so the arcade is in shade.
  EXPECT_GT(travel.z, 0.5f);
}

TEST_F(CourtyardContent, SceneExtrasCarrySkyDensityAndProbes) {
  ASSERT_EQ(model->scenes.size(), 1u);
  const tinygltf::Value& glim = glimExtras(model->scenes[0].extras);
  ASSERT_TRUE(glim.IsObject());
  const tinygltf::Value& sky = glim.Get("sky");
  for (const char* key : {"zenith", "horizon", "ground"}) {
    const std::vector<float> rgb = numbers(sky.Get(key));
    ASSERT_EQ(rgb.size(), 3u) << key;
    for (float c : rgb) EXPECT_GT(c, 0.0f) << key;
  }
  // A gradient: the zenith is bluer than the horizon.
  EXPECT_GT(numbers(sky.Get("zenith"))[2] - numbers(sky.Get("zenith"))[0],
            numbers(sky.Get("horizon"))[2] - numbers(sky.Get("horizon"))[0]);
  const double tpm = glim.Get("texelsPerMeter").GetNumberAsDouble();
  EXPECT_GE(tpm, 4.0);
  EXPECT_LE(tpm, 8.0);
  const tinygltf::Value& probes = glim.Get("probes");
  const std::vector<float> lo = numbers(probes.Get("min")), hi = numbers(probes.Get("max"));
  ASSERT_EQ(lo.size(), 3u);
  ASSERT_EQ(hi.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_LT(lo[static_cast<size_t>(i)], hi[static_cast<size_t>(i)]);
  EXPECT_EQ(probes.Get("spacing").GetNumberAsDouble(), 2.0);
}

TEST_F(CourtyardContent, TwoSphereLampsAndOneBoxLightUnderTheArcade) {
  int spheres = 0, boxes = 0;
  for (size_t i = 0; i < model->nodes.size(); ++i) {
    const tinygltf::Value& glim = glimExtras(model->nodes[i].extras);
    if (!glim.IsObject() || !glim.Has("light")) continue;
    const tinygltf::Value& light = glim.Get("light");
    const std::vector<float> radiance = numbers(light.Get("radiance"));
    ASSERT_EQ(radiance.size(), 3u);
    for (float c : radiance) EXPECT_GT(c, 0.0f);
    const std::string type = light.Get("type").Get<std::string>();
    if (type == "sphere") {
      ++spheres;
      EXPECT_GT(light.Get("radius").GetNumberAsDouble(), 0.0);
    } else if (type == "box") {
      ++boxes;
      const std::vector<float> size = numbers(light.Get("size"));
      ASSERT_EQ(size.size(), 3u);
      for (float c : size) EXPECT_GT(c, 0.0f);
    } else {
      ADD_FAILURE() << "unknown light type " << type;
    }
    EXPECT_TRUE(underArcadeRoof(position(static_cast<int>(i)))) << model->nodes[i].name;
  }
  EXPECT_EQ(spheres, 2);
  EXPECT_EQ(boxes, 1);
}

TEST_F(CourtyardContent, DynamicObjectsStandInSunAndInShade) {
  int inShade = 0, inSun = 0;
  for (size_t i = 0; i < model->nodes.size(); ++i) {
    const tinygltf::Node& n = model->nodes[i];
    if (!isDynamic(n)) continue;
    // A dynamic object is a mesh, or a group whose parts move with it.
    ASSERT_TRUE(n.mesh >= 0 || !n.children.empty()) << n.name;
    if (n.name.rfind("skin_", 0) == 0) continue;  // the skin row is counted elsewhere
    (underArcadeRoof(position(static_cast<int>(i))) ? inShade : inSun)++;
  }
  EXPECT_GE(inSun, 2);
  EXPECT_GE(inShade, 2);
}

TEST_F(CourtyardContent, SkinSpheresSpanTheCurvatureRange) {
  std::map<int, float> skinMaterials;  // index -> curvatureScale
  for (size_t i = 0; i < model->materials.size(); ++i) {
    const tinygltf::Value& glim = glimExtras(model->materials[i].extras);
    if (glim.IsObject() && glim.Has("skin")) {
      skinMaterials[static_cast<int>(i)] = static_cast<float>(glim.Get("skin").Get("curvatureScale").GetNumberAsDouble());
    }
  }
  ASSERT_FALSE(skinMaterials.empty());
  // The cooker's mapping (cooker/skin/mesh_curvature.h): 1/r = |H| * curvatureScale / 1000 in
  // skin units, and the seed's c in [0,1] <-> 1/r = c * (1/2 - 1/16) + 1/16.
  std::vector<float> c;
  for (const tinygltf::Node& n : model->nodes) {
    if (n.mesh < 0) continue;
    const tinygltf::Primitive& p = model->meshes[static_cast<size_t>(n.mesh)].primitives[0];
    auto skin = skinMaterials.find(p.material);
    if (skin == skinMaterials.end()) continue;
    const tinygltf::Accessor& a = model->accessors[static_cast<size_t>(p.attributes.at("POSITION"))];
    const float radiusMetres = static_cast<float>(a.maxValues[1] - a.minValues[1]) * 0.5f;
    const float curvatureUnits = skin->second / (1000.0f * radiusMetres);
    c.push_back((curvatureUnits - 1.0f / 16.0f) / (0.5f - 1.0f / 16.0f));
  }
  ASSERT_GE(c.size(), 3u);
  std::sort(c.begin(), c.end());
  EXPECT_NEAR(c.front(), 0.0f, 0.01f);  // r = 16 units
  EXPECT_NEAR(c.back(), 1.0f, 0.01f);   // r = 2 units
  EXPECT_TRUE(std::any_of(c.begin(), c.end(), [](float v) { return std::abs(v - 0.5f) < 0.05f; }));
}

TEST_F(CourtyardContent, HasAStaticMetallicYellowPanel) {
  bool found = false;
  const std::vector<bool> dynamic = dynamicNodes(*model);
  for (size_t i = 0; i < model->nodes.size(); ++i) {
    const tinygltf::Node& n = model->nodes[i];
    if (n.mesh < 0 || dynamic[i]) continue;
    const tinygltf::Primitive& p = model->meshes[static_cast<size_t>(n.mesh)].primitives[0];
    if (p.material < 0) continue;
    const auto& pbr = model->materials[static_cast<size_t>(p.material)].pbrMetallicRoughness;
    const auto& rgb = pbr.baseColorFactor;
    if (pbr.metallicFactor == 1.0 && rgb[0] > 0.7 && rgb[1] > 0.6 && rgb[2] < 0.4) {
      found = true;
      EXPECT_TRUE(p.attributes.count("TEXCOORD_1")) << n.name << " must be lightmapped";
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(CourtyardContent, AlbedosAreNeverPureWhite) {
  for (const tinygltf::Material& m : model->materials) {
    const auto& rgb = m.pbrMetallicRoughness.baseColorFactor;
    ASSERT_EQ(rgb.size(), 4u);
    if (m.pbrMetallicRoughness.metallicFactor > 0.0) continue;  // a metal's colour is its F0
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(rgb[static_cast<size_t>(i)], 0.85) << m.name;
      EXPECT_GT(rgb[static_cast<size_t>(i)], 0.0) << m.name;
    }
  }
}

TEST_F(CourtyardContent, EveryMeshHasNormalsAndMaterialUVs) {
  for (const tinygltf::Mesh& mesh : model->meshes) {
    for (const tinygltf::Primitive& p : mesh.primitives) {
      EXPECT_TRUE(p.attributes.count("NORMAL")) << mesh.name;
      EXPECT_TRUE(p.attributes.count("TEXCOORD_0")) << mesh.name;
      EXPECT_GE(p.material, 0) << mesh.name;
      const std::vector<glm::vec3> normals = readVec3(*model, p.attributes.at("NORMAL"));
      for (const glm::vec3& n : normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f) << mesh.name;
    }
  }
}

TEST_F(CourtyardContent, WallsAreSeveralBoxesAndMeshesAreInstanced) {
  int wallPieces = 0;
  std::map<int, int> uses;
  for (const tinygltf::Node& n : model->nodes) {
    if (n.name.rfind("wall_", 0) == 0 && n.mesh >= 0) ++wallPieces;
    if (n.mesh >= 0) ++uses[n.mesh];
  }
  EXPECT_GE(wallPieces, 10);  // 4 walls, 2 doorways, 2 windows
  EXPECT_TRUE(std::any_of(uses.begin(), uses.end(), [](auto& u) { return u.second >= 10; }))
      << "the arcade columns should share one mesh";
}

}  // namespace
}  // namespace glim::sample::test
