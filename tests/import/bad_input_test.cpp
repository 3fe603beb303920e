// One test per class of bad input: an error naming the file and the element,
// exit code 2 from glimcook, never a crash. Degenerate triangles and
// unreadable textures are not errors: dropped and counted / warned about.
#include <cmath>
#include <limits>

#include "tests/import/import_test_util.h"

namespace glim::test {
namespace {

// Imports `path`, expects an error containing every one of `parts`, and the same from the CLI.
void expectError(const std::string& path, std::initializer_list<std::string> parts) {
  auto s = cook::importScene(path);
  ASSERT_FALSE(s.ok()) << path << " imported but should not have";
  for (const auto& part : parts) EXPECT_NE(s.message().find(part), std::string::npos) << "message: " << s.message();
  const auto cli = runGlimcook("inspect " + path);
  EXPECT_EQ(cli.exitCode, 2) << cli.output;
  EXPECT_NE(cli.output.find(s.message()), std::string::npos) << cli.output;
}

TEST(BadInput, MissingBin) {
  TempDir dir;
  auto q = makeQuad();
  const std::string path = dir.writeJson("quad.gltf", q.doc);  // quad.bin never written
  expectError(path, {"quad.gltf: buffer 0", "quad.bin"});
}

TEST(BadInput, TruncatedBin) {
  TempDir dir;
  auto q = makeQuad();
  q.bin.resize(60);
  expectError(writeQuad(dir, q), {"quad.gltf: buffer 0", "truncated", "60 bytes"});
}

TEST(BadInput, TruncatedGlb) {
  const std::string glb = sharedAsset("khronos/Box/glTF-Binary/Box.glb");
  GLIM_REQUIRE_ASSET(glb);
  std::ifstream f(glb, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  TempDir dir;
  for (size_t keep : {size_t(10), size_t(100), bytes.size() - 40}) {
    SCOPED_TRACE(keep);
    expectError(dir.write("Box.glb", std::vector<uint8_t>(bytes.begin(), bytes.begin() + std::ptrdiff_t(keep))),
                {"Box.glb: GLB", "truncated"});
  }
}

TEST(BadInput, BufferViewPastBufferEnd) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["bufferViews"][2]["byteOffset"] = 88;
  expectError(writeQuad(dir, q), {"quad.gltf: bufferView 2", "past the end of buffer 0"});
}

TEST(BadInput, AccessorPastBufferViewEnd) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["accessors"][0]["count"] = 5;  // 60 bytes of VEC3 in a 48-byte view
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 0", "past the end of bufferView 0"});
  q.doc["accessors"][0]["count"] = 4;
  q.doc["accessors"][0]["byteOffset"] = 4;
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 0", "bufferView 0"});
}

TEST(BadInput, AccessorIndexOutOfRange) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 7;
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 7", "does not exist"});
}

TEST(BadInput, IndexValueOutOfRange) {
  TempDir dir;
  auto q = makeQuad();
  const uint16_t bad = 9;
  std::memcpy(q.bin.data() + 80 + 2 * 4, &bad, 2);  // index element 4 -> vertex 9 of 4
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 2", "index 9 at element 4", "vertex count 4"});
}

TEST(BadInput, WrongComponentTypes) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["accessors"][2]["componentType"] = 5126;  // FLOAT indices
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 2", "indices", "5126"});
  q = makeQuad();
  q.doc["accessors"][0]["componentType"] = 5123;  // UNSIGNED_SHORT positions (KHR_mesh_quantization is not supported)
  q.doc["accessors"][0]["count"] = 4;
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 0", "POSITION", "5123"});
  q = makeQuad();
  q.doc["accessors"][0]["type"] = "VEC2";
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 0", "POSITION needs 3 components"});
  q = makeQuad();
  q.doc["accessors"][1]["componentType"] = 5121;  // UNSIGNED_BYTE uv, not normalized
  expectError(writeQuad(dir, q), {"quad.gltf: accessor 1", "TEXCOORD"});
}

TEST(BadInput, NonFinitePositions) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    TempDir dir;
    auto q = makeQuad();
    std::memcpy(q.bin.data() + 4 * 7, &bad, 4);  // vertex 2, y
    expectError(writeQuad(dir, q), {"quad.gltf: accessor 0", "POSITION vertex 2 is not finite"});
  }
}

TEST(BadInput, DegenerateTrianglesAreDroppedAndCounted) {
  TempDir dir;
  auto q = makeQuad();
  // Second triangle (2, 1, 3) becomes (2, 1, 1): collapsed. Then a zero-area one: three collinear points.
  const uint16_t one = 1;
  std::memcpy(q.bin.data() + 80 + 2 * 5, &one, 2);
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives[0].triangleCount(), 1u);
  EXPECT_EQ(s->stats.degenerateTrianglesDropped, 1u);

  q = makeQuad();
  const float collinear[] = {0.5f, 0.5f, 0.0f};  // vertex 3 on the line from vertex 1 to vertex 2
  std::memcpy(q.bin.data() + 36, collinear, 12);
  s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(s->meshes[0].primitives[0].triangleCount(), 1u);
  EXPECT_EQ(s->stats.degenerateTrianglesDropped, 1u);
  const auto cli = runGlimcook("inspect " + dir.file("quad.gltf") + " --json");
  EXPECT_EQ(cli.exitCode, 0);
  EXPECT_EQ(json::parse(cli.output)["degenerateTrianglesDropped"], 1);
}

TEST(BadInput, UnsupportedRequiredExtension) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  q.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  expectError(writeQuad(dir, q), {"quad.gltf: /extensionsRequired/0", "KHR_mesh_quantization", "not supported"});
}

TEST(BadInput, SupportedRequiredExtensionIsFine) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["extensionsUsed"] = {"KHR_materials_emissive_strength"};
  q.doc["extensionsRequired"] = {"KHR_materials_emissive_strength"};
  auto s = cook::importScene(writeQuad(dir, q));
  EXPECT_TRUE(s.ok()) << s.message();
}

TEST(BadInput, UnreadableTextureWarnsAndUsesTheFactor) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["images"] = json::parse(R"([{"uri": "missing.png"}, {"uri": "garbage.png"}])");
  q.doc["textures"] = json::parse(R"([{"source": 0}, {"source": 1}])");
  q.doc["materials"] = json::parse(R"([{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 1, 1],
      "baseColorTexture": {"index": 0}}, "emissiveTexture": {"index": 1}}])");
  q.doc["meshes"][0]["primitives"][0]["material"] = 0;
  dir.write("garbage.png", std::string("this is not a PNG"));
  auto s = cook::importScene(writeQuad(dir, q));
  ASSERT_TRUE(s.ok()) << s.message();
  const auto& m = s->materials[0];
  EXPECT_FALSE(m.baseColorTexture.valid());
  EXPECT_FALSE(m.emissiveTexture.valid());
  EXPECT_EQ(m.baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  ASSERT_GE(s->warnings.size(), 2u);
  std::string all;
  for (const auto& w : s->warnings) all += w + "\n";
  EXPECT_NE(all.find("quad.gltf: image 0"), std::string::npos) << all;
  EXPECT_NE(all.find("quad.gltf: image 1"), std::string::npos) << all;
  const auto cli = runGlimcook("inspect " + dir.file("quad.gltf"));
  EXPECT_EQ(cli.exitCode, 0);
  EXPECT_NE(cli.output.find("image 1"), std::string::npos) << cli.output;
}

TEST(BadInput, NotJson) {
  TempDir dir;
  expectError(dir.write("broken.gltf", std::string("{\"asset\": {\"version\": \"2.0\"")), {"broken.gltf: JSON"});
}

TEST(BadInput, MissingFile) {
  TempDir dir;
  expectError(dir.file("nothere.gltf"), {"nothere.gltf", "cannot open"});
}

TEST(BadInput, NodeCycle) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["nodes"] = json::parse(R"([{"mesh": 0, "children": [1]}, {"children": [0]}])");
  expectError(writeQuad(dir, q), {"quad.gltf: node 0", "reached twice"});
}

TEST(BadInput, MaterialOutOfRange) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["meshes"][0]["primitives"][0]["material"] = 3;
  expectError(writeQuad(dir, q), {"quad.gltf: mesh 0 primitive 0", "material 3 does not exist"});
}

TEST(BadInput, CorruptDracoData) {
  const std::string draco = sharedAsset("khronos/Box/glTF-Draco/Box.gltf");
  GLIM_REQUIRE_ASSET(draco);
  TempDir dir;
  std::filesystem::copy_file(draco, dir.file("Box.gltf"));
  std::ifstream f(sharedAsset("khronos/Box/glTF-Draco/Box.bin"), std::ios::binary);
  std::vector<uint8_t> bin((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  for (size_t i = 8; i < bin.size(); i += 3) bin[i] = uint8_t(bin[i] * 31 + 7);
  dir.write("Box.bin", bin);
  expectError(dir.file("Box.gltf"), {"Box.gltf: mesh 0 primitive 0 KHR_draco_mesh_compression"});
}

TEST(BadInput, DracoAttributeIdMissing) {
  const std::string draco = sharedAsset("khronos/Box/glTF-Draco/Box.gltf");
  GLIM_REQUIRE_ASSET(draco);
  TempDir dir;
  json doc = json::parse(std::ifstream(draco));
  doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["NORMAL"] = 42;
  std::filesystem::copy_file(sharedAsset("khronos/Box/glTF-Draco/Box.bin"), dir.file("Box.bin"));
  expectError(dir.writeJson("Box.gltf", doc), {"Box.gltf: mesh 0 primitive 0 KHR_draco_mesh_compression", "NORMAL", "42"});
}

TEST(BadInput, FromMemoryRefusesExternalFiles) {
  auto q = makeQuad();
  const std::string text = q.doc.dump();
  auto s = cook::importSceneFromMemory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "mem.gltf", "");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("mem.gltf: buffer 0"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("not allowed"), std::string::npos) << s.message();
}

TEST(BadInput, UsageErrorsExitWithOne) {
  EXPECT_EQ(runGlimcook("inspect").exitCode, 1);
  EXPECT_EQ(runGlimcook("inspect a.gltf b.gltf").exitCode, 1);
}

}  // namespace
}  // namespace glim::test
