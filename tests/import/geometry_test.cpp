// Primitive topology and attribute encodings: strips and fans become
// triangle lists, non-indexed primitives get sequential indices, points and
// lines are skipped with a warning; sparse and normalized accessors; material
// texture slots with KHR_texture_transform; .glb from memory.
#include "cooker/import/import.h"
#include "tests/import/import_test_util.h"

namespace glim::test {
namespace {

TEST(Geometry, NonIndexedGetsSequentialIndices) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["meshes"][0]["primitives"][0].erase("indices");
  q.doc["accessors"][0]["count"] = 3;
  q.doc["accessors"][1]["count"] = 3;
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives[0].indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(Geometry, StripsAndFansBecomeTriangleLists) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["meshes"][0]["primitives"][0].erase("indices");
  q.doc["meshes"][0]["primitives"][0]["mode"] = 5;  // strip 0 1 2 3 -> (0 1 2) (1 3 2)
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives[0].indices, (std::vector<uint32_t>{0, 1, 2, 1, 3, 2}));

  q.doc["meshes"][0]["primitives"][0]["mode"] = 6;  // fan 0 1 3 2 via indices -> (1 3 0) (3 2 0)
  q.doc["meshes"][0]["primitives"][0]["indices"] = 2;
  q.doc["accessors"][2]["count"] = 4;
  const std::vector<uint16_t> fan = {0, 1, 3, 2};
  std::memcpy(q.bin.data() + 80, fan.data(), 8);
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives[0].indices, (std::vector<uint32_t>{1, 3, 0, 3, 2, 0}));
}

TEST(Geometry, PointsAndLinesAreSkippedWithAWarning) {
  TempDir dir;
  auto q = makeQuad();
  json lines = q.doc["meshes"][0]["primitives"][0];
  lines["mode"] = 1;
  q.doc["meshes"][0]["primitives"].push_back(lines);
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives.size(), 1u);
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_NE(s->warnings[0].find("quad.gltf: mesh 0 primitive 1"), std::string::npos) << s->warnings[0];

  q.doc["meshes"][0]["primitives"][0]["mode"] = 9;
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("mode 9"), std::string::npos);
}

TEST(Geometry, SparseAndNormalizedAccessors) {
  TempDir dir;
  auto q = makeQuad();
  // Sparse: vertex 3 of POSITION replaced by (2, 2, 0). Normalized UNSIGNED_SHORT uvs for TEXCOORD_1.
  const size_t sparseAt = q.bin.size();
  append(q.bin, std::vector<uint8_t>{3, 0, 0, 0});
  append(q.bin, std::vector<float>{2, 2, 0});
  const size_t uvAt = q.bin.size();
  append(q.bin, std::vector<uint16_t>{0, 0, 65535, 0, 0, 65535, 65535, 32768});
  q.doc["buffers"][0]["byteLength"] = q.bin.size();
  q.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", sparseAt}, {"byteLength", 1}});
  q.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", sparseAt + 4}, {"byteLength", 12}});
  q.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", uvAt}, {"byteLength", 16}});
  q.doc["accessors"][0]["sparse"] = json::parse(R"({"count": 1, "indices": {"bufferView": 3, "componentType": 5121}, "values": {"bufferView": 4}})");
  q.doc["accessors"].push_back({{"bufferView", 5}, {"componentType", 5123}, {"normalized", true}, {"count", 4}, {"type", "VEC2"}});
  q.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = 3;
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  const auto& p = s->meshes[0].primitives[0];
  EXPECT_EQ(p.positions[3], glm::vec3(2, 2, 0));
  EXPECT_EQ(p.positions[2], glm::vec3(0, 1, 0));
  EXPECT_EQ(p.uv1[1], glm::vec2(1, 0));
  EXPECT_NEAR(p.uv1[3].y, 32768.0f / 65535.0f, 1e-6f);
  EXPECT_EQ(p.bounds.max, glm::vec3(2, 2, 0));

  q.doc["accessors"][0]["sparse"]["count"] = 9;  // more substitutions than elements
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("quad.gltf: accessor 0 sparse"), std::string::npos) << s.message();
}

TEST(Geometry, MaterialTexturesAndTransform) {
  TempDir dir;
  auto q = makeQuad();
  // A 1x1 PNG, embedded as a data URI.
  q.doc["images"] = json::parse(R"([{"uri": "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR4nGP4z8DwHwAFAAH/iZk9HQAAAABJRU5ErkJggg=="}])");
  q.doc["textures"] = json::parse(R"([{"source": 0}])");
  q.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
  q.doc["materials"] = json::parse(R"([{"name": "m",
      "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0.25, "roughnessFactor": 0.75,
        "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0.25], "scale": [2, 3], "rotation": 0.5, "texCoord": 1}}},
        "metallicRoughnessTexture": {"index": 0}},
      "normalTexture": {"index": 0, "scale": 0.5}, "occlusionTexture": {"index": 0, "strength": 0.8},
      "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 0.5, 0.25],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 6}},
      "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": true}])");
  q.doc["meshes"][0]["primitives"][0]["material"] = 0;
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->images.size(), 1u);
  EXPECT_EQ(s->images[0].width, 1);
  EXPECT_EQ(s->images[0].rgba.size(), 4u);
  const auto& m = s->materials[0];
  EXPECT_EQ(m.name, "m");
  EXPECT_FLOAT_EQ(m.metallicFactor, 0.25f);
  EXPECT_FLOAT_EQ(m.roughnessFactor, 0.75f);
  EXPECT_EQ(m.emissive, glm::vec3(6, 3, 1.5f));
  for (const auto* t : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.occlusionTexture, &m.emissiveTexture})
    EXPECT_EQ(t->image, 0);
  ASSERT_TRUE(m.baseColorTexture.transform.has_value());
  EXPECT_EQ(m.baseColorTexture.transform->offset, glm::vec2(0.5f, 0.25f));
  EXPECT_EQ(m.baseColorTexture.transform->scale, glm::vec2(2, 3));
  EXPECT_FLOAT_EQ(m.baseColorTexture.transform->rotation, 0.5f);
  EXPECT_EQ(m.baseColorTexture.transform->texCoord, 1);
  EXPECT_FALSE(m.emissiveTexture.transform.has_value());
  EXPECT_FLOAT_EQ(m.normalTexture.scale, 0.5f);
  EXPECT_FLOAT_EQ(m.occlusionTexture.scale, 0.8f);
  EXPECT_EQ(m.alphaMode, cook::AlphaMode::Mask);
  EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
  EXPECT_TRUE(m.doubleSided);
  EXPECT_TRUE(s->warnings.empty());

  // Something glim does not honour is warned about.
  q.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["EXT_foo"] = json::object();
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(s->warnings.size(), 1u);
  EXPECT_NE(s->warnings[0].find("EXT_foo"), std::string::npos);
}

TEST(Geometry, GlbFromMemory) {
  const std::string path = sharedAsset("khronos/Box/glTF-Binary/Box.glb");
  GLIM_REQUIRE_ASSET(path);
  std::ifstream f(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto s = cook::importSceneFromMemory(bytes.data(), bytes.size(), "Box.glb", "");
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives[0].triangleCount(), 12u);
}

}  // namespace
}  // namespace glim::test
