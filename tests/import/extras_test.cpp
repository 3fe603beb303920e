// extras.glim: every name of docs/gltf-conventions.md is read into the Scene,
// and a bad value is an error naming its JSON pointer.
#include <OpenImageIO/imageio.h>

#include "tests/import/import_test_util.h"

namespace glim::test {
namespace {

cook::Scene importOk(const TempDir& dir, const QuadFiles& q) {
  auto s = cook::importScene(writeQuad(dir, q));
  EXPECT_TRUE(s.ok()) << s.message();
  return s.ok() ? std::move(s.value()) : cook::Scene{};
}

std::string importError(const TempDir& dir, const QuadFiles& q) {
  auto s = cook::importScene(writeQuad(dir, q));
  EXPECT_FALSE(s.ok());
  return s.ok() ? "" : s.message();
}

TEST(GlimExtras, ConstantSky) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["scenes"][0]["extras"]["glim"]["sky"] = json::parse(R"({"radiance": [0.5, 1, 2]})");
  const auto s = importOk(dir, q);
  EXPECT_EQ(s.sky.type, cook::SkyType::Constant);
  EXPECT_EQ(s.sky.radiance, glm::vec3(0.5f, 1.0f, 2.0f));
}

TEST(GlimExtras, GradientSky) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["scenes"][0]["extras"]["glim"]["sky"] = json::parse(R"({"zenith": [1, 2, 3], "horizon": [4, 5, 6], "ground": [0.1, 0.2, 0.3]})");
  const auto s = importOk(dir, q);
  EXPECT_EQ(s.sky.type, cook::SkyType::Gradient);
  EXPECT_EQ(s.sky.zenith, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.sky.horizon, glm::vec3(4, 5, 6));
  EXPECT_EQ(s.sky.ground, glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(GlimExtras, ImageSkyIsReadLinear) {
  TempDir dir;
  // A 4x2 float EXR: each pixel's red channel is its index.
  const std::string exr = dir.file("sky.exr");
  {
    auto out = OIIO::ImageOutput::create(exr);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(4, 2, 3, OIIO::TypeDesc::FLOAT);
    std::vector<float> px(4 * 2 * 3, 0.25f);
    for (int i = 0; i < 8; ++i) px[size_t(i) * 3] = float(i);
    ASSERT_TRUE(out->open(exr, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    out->close();
  }
  auto q = makeQuad();
  q.doc["scenes"][0]["extras"]["glim"]["sky"] = json::parse(R"({"image": "sky.exr", "scale": 3})");
  const auto s = importOk(dir, q);
  EXPECT_EQ(s.sky.type, cook::SkyType::Image);
  EXPECT_FLOAT_EQ(s.sky.scale, 3.0f);
  EXPECT_EQ(s.sky.image, exr);
  ASSERT_EQ(s.sky.imageWidth, 4);
  ASSERT_EQ(s.sky.imageHeight, 2);
  ASSERT_EQ(s.sky.imageRgb.size(), 24u);
  EXPECT_FLOAT_EQ(s.sky.imageRgb[5 * 3], 5.0f);
  EXPECT_FLOAT_EQ(s.sky.imageRgb[5 * 3 + 1], 0.25f);

  q.doc["scenes"][0]["extras"]["glim"]["sky"]["image"] = "nope.hdr";
  EXPECT_NE(importError(dir, q).find("quad.gltf: /scenes/0/extras/glim/sky/image"), std::string::npos);
}

TEST(GlimExtras, TexelsPerMeterAndProbes) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["scenes"][0]["extras"]["glim"] = json::parse(R"({"texelsPerMeter": 12.5,
      "probes": {"min": [-1, 0, -1], "max": [1, 2, 1], "spacing": 0.5}})");
  auto s = importOk(dir, q);
  ASSERT_TRUE(s.texelsPerMeter.has_value());
  EXPECT_FLOAT_EQ(*s.texelsPerMeter, 12.5f);
  ASSERT_EQ(s.probeVolumes.size(), 1u);
  EXPECT_EQ(s.probeVolumes[0].min, glm::vec3(-1, 0, -1));
  EXPECT_EQ(s.probeVolumes[0].max, glm::vec3(1, 2, 1));
  EXPECT_FLOAT_EQ(s.probeVolumes[0].spacing, 0.5f);

  // An array of volumes; spacing defaults to 2 m.
  q.doc["scenes"][0]["extras"]["glim"]["probes"] = json::parse(R"([{"min": [0, 0, 0], "max": [1, 1, 1]},
      {"min": [5, 0, 0], "max": [6, 1, 1], "spacing": 1}])");
  s = importOk(dir, q);
  ASSERT_EQ(s.probeVolumes.size(), 2u);
  EXPECT_FLOAT_EQ(s.probeVolumes[0].spacing, 2.0f);
  EXPECT_FLOAT_EQ(s.probeVolumes[1].spacing, 1.0f);
}

TEST(GlimExtras, DynamicNode) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["nodes"] = json::parse(R"([{"mesh": 0, "extras": {"glim": {"dynamic": true}}, "children": [1]}, {"mesh": 0}, {"mesh": 0}])");
  q.doc["scenes"][0]["nodes"] = {0, 2};
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.instances.size(), 3u);
  EXPECT_TRUE(s.instances[0].dynamic);
  EXPECT_FALSE(s.instances[0].lightmapped);  // dynamic objects are probe-lit even with TEXCOORD_1
  EXPECT_TRUE(s.instances[1].dynamic);       // the child of a dynamic node moves with it
  EXPECT_FALSE(s.instances[2].dynamic);
  EXPECT_TRUE(s.instances[2].lightmapped);
}

TEST(GlimExtras, SphereAndBoxLights) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["nodes"] = json::parse(R"([{"mesh": 0},
      {"name": "lamp", "translation": [1, 2, 3], "extras": {"glim": {"light": {"type": "sphere", "radius": 0.25, "radiance": [10, 9, 8]}}}},
      {"name": "panel", "scale": [2, 2, 2], "extras": {"glim": {"light": {"type": "box", "size": [1, 0.1, 2], "radiance": [5, 5, 5]}}}}])");
  q.doc["scenes"][0]["nodes"] = {0, 1, 2};
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.shapeLights.size(), 2u);
  const auto& lamp = s.shapeLights[0];
  EXPECT_EQ(lamp.type, cook::ShapeType::Sphere);
  EXPECT_EQ(lamp.name, "lamp");
  EXPECT_FLOAT_EQ(lamp.radius, 0.25f);
  EXPECT_EQ(lamp.radiance, glm::vec3(10, 9, 8));
  EXPECT_EQ(glm::vec3(lamp.transform[3]), glm::vec3(1, 2, 3));
  const auto& panel = s.shapeLights[1];
  EXPECT_EQ(panel.type, cook::ShapeType::Box);
  EXPECT_EQ(panel.size, glm::vec3(1, 0.1f, 2));
  EXPECT_FLOAT_EQ(panel.transform[0][0], 2.0f);
  EXPECT_EQ(panel.node, 2);
}

TEST(GlimExtras, SkinMaterial) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["materials"] = json::parse(R"([{"extras": {"glim": {"skin": {"curvatureScale": 2.5}}}}, {"extras": {"glim": {"skin": {}}}}, {}])");
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.materials.size(), 3u);
  ASSERT_TRUE(s.materials[0].skin.has_value());
  EXPECT_FLOAT_EQ(s.materials[0].skin->curvatureScale, 2.5f);
  ASSERT_TRUE(s.materials[1].skin.has_value());
  EXPECT_FLOAT_EQ(s.materials[1].skin->curvatureScale, 1.0f);
  EXPECT_FALSE(s.materials[2].skin.has_value());
}

TEST(GlimExtras, NamedCamerasAreViews) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["cameras"] = json::parse(R"([{"name": "overview", "type": "perspective", "perspective": {"yfov": 0.9, "znear": 0.05, "aspectRatio": 1.5}},
      {"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 1, "znear": 0.1, "zfar": 10}},
      {"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}])");
  q.doc["nodes"] = json::parse(R"([{"mesh": 0}, {"camera": 0, "translation": [0, 1, 5]},
      {"name": "top", "camera": 1}, {"camera": 2}])");
  q.doc["scenes"][0]["nodes"] = {0, 1, 2, 3};
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.cameras.size(), 2u);  // the unnamed camera on an unnamed node is not a view
  EXPECT_EQ(s.cameras[0].name, "overview");
  EXPECT_TRUE(s.cameras[0].perspective);
  EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.9f);
  EXPECT_FLOAT_EQ(s.cameras[0].aspect, 1.5f);
  EXPECT_EQ(glm::vec3(s.cameras[0].transform[3]), glm::vec3(0, 1, 5));
  EXPECT_EQ(s.cameras[1].name, "top");  // named by its node
  EXPECT_FALSE(s.cameras[1].perspective);
  EXPECT_FLOAT_EQ(s.cameras[1].xmag, 2.0f);
}

TEST(GlimExtras, BadValuesNameTheirJsonPointer) {
  struct Case { const char* where; const char* extras; const char* pointer; };
  const Case cases[] = {
      {"scene", R"({"glim": {"sky": {"radiance": [1, 2]}}})", "/scenes/0/extras/glim/sky/radiance"},
      {"scene", R"({"glim": {"sky": {"zenith": [1, 1, 1]}}})", "/scenes/0/extras/glim/sky/horizon"},
      {"scene", R"({"glim": {"sky": {"radiance": [1, -1, 1]}}})", "/scenes/0/extras/glim/sky/radiance"},
      {"scene", R"({"glim": {"sky": {}}})", "/scenes/0/extras/glim/sky"},
      {"scene", R"({"glim": {"texelsPerMeter": -4}})", "/scenes/0/extras/glim/texelsPerMeter"},
      {"scene", R"({"glim": {"probes": {"min": [2, 0, 0], "max": [1, 1, 1]}}})", "/scenes/0/extras/glim/probes"},
      {"scene", R"({"glim": 3})", "/scenes/0/extras/glim"},
      {"node", R"({"glim": {"dynamic": "yes"}})", "/nodes/0/extras/glim/dynamic"},
      {"node", R"({"glim": {"light": {"type": "sphere", "radiance": [1, 1, 1]}}})", "/nodes/0/extras/glim/light/radius"},
      {"node", R"({"glim": {"light": {"type": "cone", "radiance": [1, 1, 1]}}})", "/nodes/0/extras/glim/light/type"},
      {"node", R"({"glim": {"light": {"type": "box", "size": [1, 0, 1], "radiance": [1, 1, 1]}}})", "/nodes/0/extras/glim/light/size"},
      {"material", R"({"glim": {"skin": {"curvatureScale": 0}}})", "/materials/0/extras/glim/skin/curvatureScale"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.extras);
    TempDir dir;
    auto q = makeQuad();
    const json extras = json::parse(c.extras);
    if (std::string(c.where) == "scene") q.doc["scenes"][0]["extras"] = extras;
    else if (std::string(c.where) == "node") q.doc["nodes"][0]["extras"] = extras;
    else q.doc["materials"] = json::array({json{{"extras", extras}}});
    const std::string msg = importError(dir, q);
    EXPECT_NE(msg.find(std::string("quad.gltf: ") + c.pointer), std::string::npos) << msg;
  }
}

TEST(GlimExtras, LightmapAndUnwrapOnMeshesAndNodes) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["meshes"][0]["extras"]["glim"] = json::parse(R"({"unwrap": false, "lightmap": true})");
  q.doc["nodes"][0]["extras"]["glim"] = json::parse(R"({"lightmap": false})");
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].unwrap, std::optional<bool>(false));
  EXPECT_EQ(s.meshes[0].lightmap, std::optional<bool>(true));
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.instances[0].lightmap, std::optional<bool>(false));
  EXPECT_TRUE(s.warnings.empty());
  // glimcook inspect shows each instance's choice and why.
  auto cli = runGlimcook("inspect " + writeQuad(dir, q) + " --json");
  ASSERT_EQ(cli.exitCode, 0) << cli.output;
  json lighting = json::parse(cli.output)["instanceLighting"];
  ASSERT_EQ(lighting.size(), 1u);
  EXPECT_EQ(lighting[0]["lighting"], "probes");
  EXPECT_NE(lighting[0]["reason"].get<std::string>().find("the node's extras.glim.lightmap is false"), std::string::npos);
  q = makeQuad();
  cli = runGlimcook("inspect " + writeQuad(dir, q) + " --json --texels-per-meter 16");
  ASSERT_EQ(cli.exitCode, 0) << cli.output;
  lighting = json::parse(cli.output)["instanceLighting"];
  EXPECT_EQ(lighting[0]["lighting"], "lightmap");
  EXPECT_NE(lighting[0]["reason"].get<std::string>().find("authored lightmap UVs (TEXCOORD_1): lightmapped"), std::string::npos)
      << lighting[0]["reason"];
  cli = runGlimcook("inspect " + writeQuad(dir, q) + " --lightmap-min-texels 100 --texels-per-meter 4");
  ASSERT_EQ(cli.exitCode, 0) << cli.output;
  EXPECT_NE(cli.output.find("probes - small: 1 m² (16 texels at 4 texels/m)"), std::string::npos) << cli.output;
  EXPECT_EQ(runGlimcook("inspect " + writeQuad(dir, q) + " --unwrap sometimes").exitCode, 1);
  q = makeQuad();
  q.doc["meshes"][0]["extras"]["glim"] = json::parse(R"({"unwrap": "yes"})");
  EXPECT_NE(importError(dir, q).find("quad.gltf: /meshes/0/extras/glim/unwrap: not true or false"), std::string::npos);
  q = makeQuad();
  q.doc["nodes"][0]["extras"]["glim"] = json::parse(R"({"lightmap": 1})");
  EXPECT_NE(importError(dir, q).find("quad.gltf: /nodes/0/extras/glim/lightmap: not true or false"), std::string::npos);
}

TEST(GlimExtras, UnknownNamesWarn) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["scenes"][0]["extras"]["glim"]["skyy"] = 1;
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("/scenes/0/extras/glim/skyy"), std::string::npos) << s.warnings[0];
}

}  // namespace
}  // namespace glim::test

namespace glim::test {
namespace {

TEST(GlimExtras, NodeTexelsPerMeterIsTheInstancesDensity) {
  TempDir dir;
  auto q = makeQuad();
  q.doc["nodes"][0]["extras"]["glim"] = json::parse(R"({"texelsPerMeter": 32})");
  const auto s = importOk(dir, q);
  ASSERT_EQ(s.instances.size(), 1u);
  EXPECT_EQ(s.instances[0].texelsPerMeter, std::optional<float>(32.0f));
  EXPECT_TRUE(s.warnings.empty());
  // glimcook inspect judges the instance at its own density, whatever the bake's.
  auto cli = runGlimcook("inspect " + writeQuad(dir, q) + " --texels-per-meter 2");
  ASSERT_EQ(cli.exitCode, 0) << cli.output;
  EXPECT_NE(cli.output.find("1 m² (1024 texels at 32 texels/m (the node's extras.glim.texelsPerMeter))"), std::string::npos)
      << cli.output;
  q = makeQuad();
  q.doc["nodes"][0]["extras"]["glim"] = json::parse(R"({"texelsPerMeter": -1})");
  EXPECT_NE(importError(dir, q).find("quad.gltf: /nodes/0/extras/glim/texelsPerMeter: must be positive"), std::string::npos);
  q = makeQuad();
  q.doc["nodes"][0]["extras"]["glim"] = json::parse(R"({"texelsPerMeter": 1e6})");
  EXPECT_NE(importError(dir, q).find("/nodes/0/extras/glim/texelsPerMeter: must be at most 10000"), std::string::npos);
}

}  // namespace
}  // namespace glim::test
