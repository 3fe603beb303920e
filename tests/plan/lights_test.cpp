// Light for content that brings none: the default sky, --sky R,G,B|FILE, --sun.
#include <gtest/gtest.h>

#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "tests/support/fast_bake.h"
#include "tests/support/scene_builders.h"
#include "cooker/bake/bake_level.h"
#include "cooker/plan/light_overrides.h"
#include "cooker/plan/option_table.h"
#include "runtime/math/lightmap_codec.h"

namespace {

using namespace glim;
using namespace glim::cook;

// A floor and two thin walls at x = -2 and x = +2, each with a face towards +X and one towards -X.
Scene twoWalls() {
  Scene s;
  int grey = test::addMaterial(s, glm::vec3(0.7f));
  test::addGround(s, 4.0f, grey);
  test::addBox(s, {-2.2f, 0, -1}, {-2.0f, 2, 1}, false, grey);
  test::addBox(s, {2.0f, 0, -1}, {2.2f, 2, 1}, false, grey);
  return s;
}

BakeOptions fast() {
  BakeOptions o = glim::test::fastBakeOptions();
  o.texelsPerMeter = 4.0f;  // enough texels per wall to compare their means
  return o;
}

// Mean irradiance luma of the valid texels whose normal is close to `n`.
double meanFacing(const BakeDetail& d, const glm::vec3& n) {
  double sum = 0.0;
  size_t count = 0;
  for (size_t pg = 0; pg < d.texels.pages.size(); ++pg)
    for (size_t i = 0; i < d.texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = d.texels.pages[pg].texels[i];
      if (!t.valid() || glm::dot(t.normal, n) < 0.99f) continue;
      sum += math::luma(glm::max(math::shIrradiance(d.lighting.sh[pg][i], t.normal), glm::vec3(0.0f)));
      ++count;
    }
  return count ? sum / double(count) : -1.0;
}

TEST(Lights, ASceneWithoutLightBakesUnderTheDefaultSkyAndSaysSo) {
  Scene s = twoWalls();
  std::vector<std::string> warnings;
  ASSERT_TRUE(applyLightOverrides(s, BakeOptions{}, warnings).ok());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("default sky"), std::string::npos) << warnings[0];
  EXPECT_EQ(s.sky.type, SkyType::Constant);
  BakeReport report;
  BakeDetail d;
  auto level = bakeLevel(s, fast(), report, &d);
  ASSERT_TRUE(level.ok()) << level.message();
  EXPECT_GT(level->meta.lumaMax, 0.0f) << "not a black lightmap";
  // Open ground under a constant sky L: E close to pi L.
  EXPECT_GT(meanFacing(d, {0, 1, 0}), 0.5 * 3.14159 * kDefaultSkyRadiance);
  EXPECT_NE(report.plan[Effect::EmissivePass].reason.find("default sky"), std::string::npos);
  // A scene with light of its own is left alone.
  Scene lit = twoWalls();
  lit.sky.type = SkyType::Constant;
  lit.sky.radiance = glm::vec3(1.0f);
  warnings.clear();
  ASSERT_TRUE(applyLightOverrides(lit, BakeOptions{}, warnings).ok());
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(lit.sky.radiance, glm::vec3(1.0f));
}

TEST(Lights, AnEquirectangularSkyLightsTheSceneFromItsBrightSide) {
  // Black but for a bright patch around +X, 20-50 degrees above the horizon.
  const int w = 64, h = 32;
  std::vector<float> rgb(size_t(w * h * 3), 0.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float u = (float(x) + 0.5f) / float(w), v = (float(y) + 0.5f) / float(h);
      const float phi = (u - 0.5f) * 2.0f * 3.14159265f, theta = v * 3.14159265f;  // sky.h's mapping
      const glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      if (d.x > 0.6f && d.y > 0.34f && d.y < 0.77f)
        for (int c = 0; c < 3; ++c) rgb[size_t((y * w + x) * 3 + c)] = 20.0f;
    }
  const std::string path = testing::TempDir() + "/patch_sky.hdr";
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out);
  ASSERT_TRUE(out->open(path, OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()));
  out->close();

  Scene s = twoWalls();
  BakeOptions o = fast();
  o.sky = path;
  std::vector<std::string> warnings;
  ASSERT_TRUE(applyLightOverrides(s, o, warnings).ok());
  EXPECT_EQ(s.sky.type, SkyType::Image);
  BakeReport report;
  BakeDetail d;
  ASSERT_TRUE(bakeLevel(s, o, report, &d).ok());
  // Faces whose normal is +X look at the patch; faces whose normal is -X see only black sky
  // and what the floor and the lit faces bounce to them.
  const double facingPatch = meanFacing(d, {1, 0, 0});
  const double facingAway = meanFacing(d, {-1, 0, 0});
  ASSERT_GT(facingAway, 0.0) << "bounce light reaches the far side";
  EXPECT_GT(facingPatch, 5.0 * facingAway);
  // A file that is not an image is refused by name.
  o.sky = testing::TempDir() + "/not_an_image.hdr";
  std::FILE* f = std::fopen(o.sky.c_str(), "w");
  std::fputs("nothing", f);
  std::fclose(f);
  Scene again = twoWalls();
  Status st = applyLightOverrides(again, o, warnings);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("not_an_image.hdr"), std::string::npos) << st.message();
}

TEST(Lights, SunOptionPlacesTheSunByAzimuthAndElevation) {
  Scene s = twoWalls();
  BakeOptions o;
  ASSERT_TRUE(applyBakeOption(o, *findBakeOption("sun"), "90,30").ok());
  std::vector<std::string> warnings;
  ASSERT_TRUE(applyLightOverrides(s, o, warnings).ok());
  ASSERT_NE(s.sun(), nullptr);
  // From the east (+X), 30 degrees up: light travels towards -X and down.
  EXPECT_NEAR(s.sun()->direction.x, -std::cos(glm::radians(30.0f)), 1e-5f);
  EXPECT_NEAR(s.sun()->direction.y, -0.5f, 1e-5f);
  EXPECT_NEAR(s.sun()->direction.z, 0.0f, 1e-5f);
  EXPECT_FLOAT_EQ(s.sun()->intensity, kDefaultSunIntensity);
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("sun"), "90,120").ok());
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("sun"), "90").ok());
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("sky"), "1,2").ok());
  EXPECT_FALSE(applyBakeOption(o, *findBakeOption("sky"), "1,-2,3").ok());
  EXPECT_TRUE(applyBakeOption(o, *findBakeOption("sky"), "0.2,0.3,0.4").ok());
}

}  // namespace
