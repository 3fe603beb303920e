// The Khronos sample assets: the same Duck whatever its packaging, TEXCOORD_1
// as the lightmap UV set, emissive strength applied.
#include <fstream>

#include "tests/import/import_test_util.h"

namespace glim::test {
namespace {

size_t triangles(const cook::Scene& s) {
  size_t n = 0;
  for (const auto& m : s.meshes)
    for (const auto& p : m.primitives) n += p.triangleCount();
  return n;
}

TEST(KhronosAssets, DuckVariantsHaveTheSameTriangleCount) {
  const std::string plain = sharedAsset("khronos/Duck/glTF/Duck.gltf");
  GLIM_REQUIRE_ASSET(plain);
  auto a = cook::importScene(plain);
  auto b = cook::importScene(sharedAsset("khronos/Duck/glTF-Draco/Duck.gltf"));
  auto c = cook::importScene(sharedAsset("khronos/Duck/glTF-Binary/Duck.glb"));
  ASSERT_TRUE(a.ok()) << a.message();
  ASSERT_TRUE(b.ok()) << b.message();
  ASSERT_TRUE(c.ok()) << c.message();
  EXPECT_EQ(triangles(a.value()), 4212u);
  EXPECT_EQ(triangles(b.value()), triangles(a.value()));
  EXPECT_EQ(triangles(c.value()), triangles(a.value()));
  EXPECT_EQ(b->stats.dracoPrimitives, 1u);
  EXPECT_TRUE(b->meshes[0].primitives[0].draco);
  EXPECT_EQ(a->stats.dracoPrimitives, 0u);
  ASSERT_EQ(a->images.size(), 1u);
  EXPECT_TRUE(a->images[0].loaded());
  EXPECT_EQ(a->images[0].rgba.size(), size_t(a->images[0].width) * size_t(a->images[0].height) * 4);
  EXPECT_EQ(a->materials[0].baseColorTexture.image, 0);
}

TEST(KhronosAssets, InspectJsonReportsTheSameTrianglesForEveryDuck) {
  const std::string plain = sharedAsset("khronos/Duck/glTF/Duck.gltf");
  GLIM_REQUIRE_ASSET(plain);
  for (const char* v : {"glTF/Duck.gltf", "glTF-Draco/Duck.gltf", "glTF-Binary/Duck.glb"}) {
    const auto r = runGlimcook("inspect " + sharedAsset(std::string("khronos/Duck/") + v) + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const json j = json::parse(r.output);
    EXPECT_EQ(j["triangles"], 4212) << v;
    EXPECT_EQ(j["draco"], std::string(v).find("Draco") != std::string::npos) << v;
  }
}

TEST(KhronosAssets, MultiUVTestIsLightmapped) {
  const std::string path = sharedAsset("khronos/MultiUVTest/glTF/MultiUVTest.gltf");
  GLIM_REQUIRE_ASSET(path);
  for (const std::string& p : {path, sharedAsset("khronos/MultiUVTest/glTF-Binary/MultiUVTest.glb")}) {
    auto s = cook::importScene(p);
    ASSERT_TRUE(s.ok()) << s.message();
    ASSERT_EQ(s->instances.size(), 1u);
    EXPECT_TRUE(s->meshes[0].hasLightmapUV());
    EXPECT_TRUE(s->instances[0].lightmapped);
    EXPECT_FALSE(s->instances[0].dynamic);
    const auto& prim = s->meshes[0].primitives[0];
    EXPECT_EQ(prim.uv1.size(), prim.positions.size());
  }
}

TEST(KhronosAssets, DuckWithoutLightmapUVsIsProbeLit) {
  const std::string path = sharedAsset("khronos/Duck/glTF/Duck.gltf");
  GLIM_REQUIRE_ASSET(path);
  auto s = cook::importScene(path);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->instances.size(), 1u);
  EXPECT_FALSE(s->instances[0].lightmapped);
}

TEST(KhronosAssets, EmissiveIsFactorTimesStrength) {
  const std::string path = sharedAsset("khronos/EmissiveStrengthTest/glTF/EmissiveStrengthTest.gltf");
  GLIM_REQUIRE_ASSET(path);
  auto s = cook::importScene(path);
  ASSERT_TRUE(s.ok()) << s.message();
  const json doc = json::parse(std::ifstream(path));
  ASSERT_EQ(s->materials.size(), doc["materials"].size());
  int withStrength = 0;
  for (size_t i = 0; i < s->materials.size(); ++i) {
    const json& m = doc["materials"][i];
    glm::vec3 factor(0.0f);
    if (m.contains("emissiveFactor")) factor = {m["emissiveFactor"][0], m["emissiveFactor"][1], m["emissiveFactor"][2]};
    float strength = 1.0f;
    if (m.contains("extensions") && m["extensions"].contains("KHR_materials_emissive_strength")) {
      strength = m["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"];
      ++withStrength;
    }
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(s->materials[i].emissive[c], factor[c] * strength) << "material " << i;
  }
  EXPECT_GE(withStrength, 1);  // the asset exists to exercise the extension
}

}  // namespace
}  // namespace glim::test
