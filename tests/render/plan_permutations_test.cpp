// The runtime compiles no permutation the level cannot use: a level whose bake plan left
// out the sun, the skin, the sky and the probes draws without any program of those
// features, on both APIs; adding a sun and a dynamic object brings the static- and
// dynamic-shadow permutations back.
#include <gtest/gtest.h>

#include "tests/support/fast_bake.h"
#include "tests/support/scene_builders.h"
#include "cooker/bake/bake_level.h"
#include "runtime/render/view_setup.h"
#include "tier_level.h"

namespace {

using namespace glim;

cook::Scene emissiveRoom() {
  cook::Scene s;
  const int grey = test::addMaterial(s, glm::vec3(0.6f));
  const int lamp = test::addMaterial(s, glm::vec3(0.6f), glm::vec3(3.0f));
  test::addGround(s, 4.0f, grey);
  test::addBox(s, {-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f}, false, lamp);
  return s;
}

// Every feature named by the programs a frame compiled.
std::string drawnFeatures(const format::Level& level, gfx::FeatureLevel api) {
  render::ViewRequest req = test::viewRequest();
  req.api = api;
  req.width = 96;
  req.height = 64;
  auto view = render::setupView(level, req);
  EXPECT_TRUE(view.ok()) << view.message();
  if (!view) return "";
  auto image = test::renderRgb(*view, test::mainCamera(1.5f));
  EXPECT_TRUE(image.ok()) << image.message();
  std::string all;
  for (const std::string& line : view->renderer->permutationReport()) all += line + "\n";
  return all;
}

TEST(PlanPermutations, ALevelCompilesOnlyWhatItsPlanBaked) {
  for (gfx::FeatureLevel api : {gfx::FeatureLevel::Gles2, gfx::FeatureLevel::Gl3}) {
    std::string why;
    if (!test::haveContext(gfx::contextApi(api), &why)) GTEST_SKIP() << "no context: " << why;
    cook::BakeReport report;
    auto level = cook::bakeLevel(emissiveRoom(), glim::test::fastBakeOptions(), report);
    ASSERT_TRUE(level.ok()) << level.message();
    for (cook::Effect e : {cook::Effect::StaticShadow, cook::Effect::Skin, cook::Effect::Environment,
                           cook::Effect::Probes, cook::Effect::DynamicShadow})
      EXPECT_FALSE(report.plan.on(e)) << cook::effectName(e);
    const std::string drawn = drawnFeatures(*level, api);
    ASSERT_NE(drawn.find("lightmap"), std::string::npos) << drawn;
    for (const char* feature : {"skin", "environment", "esm", "hard", "depth-only", "probe", "static-shadow", "sun"})
      EXPECT_EQ(drawn.find(feature), std::string::npos) << feature << " in\n" << drawn;

    cook::Scene withSun = emissiveRoom();
    cook::PunctualLight sun;
    sun.type = cook::PunctualType::Directional;
    sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    sun.intensity = 2.0f;
    withSun.lights.push_back(sun);
    cook::Instance dyn;
    dyn.mesh = 1;
    dyn.dynamic = true;
    dyn.transform[3] = glm::vec4(1.5f, 0, 1.5f, 1);
    withSun.instances.push_back(dyn);
    auto sunLevel = cook::bakeLevel(withSun, glim::test::fastBakeOptions(), report);
    ASSERT_TRUE(sunLevel.ok()) << sunLevel.message();
    EXPECT_TRUE(report.plan.on(cook::Effect::DynamicShadow));
    const std::string sunDrawn = drawnFeatures(*sunLevel, api);
    for (const char* feature : {"static-shadow", "sun", "probe", "depth-only"})
      EXPECT_NE(sunDrawn.find(feature), std::string::npos) << feature << " not in\n" << sunDrawn;
  }
}

}  // namespace
