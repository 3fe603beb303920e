// What the runtime takes from cooker/skin: shaders_gles2/skin_fit.glsl is
// committed, and this test regenerates it from the current profile and fit and
// fails, with the command that rewrites it, when the two differ; the level's
// skin LUT holds the exact term at its texel centres (docs/skin.md, "Runtime
// permutation").
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cooker/skin/fit.h"
#include "cooker/skin/glsl_approximation.h"
#include "cooker/skin/pre_integration.h"
#include "cooker/skin/runtime_lut.h"

namespace glim::cook::skin {
namespace {

TEST(SkinRuntimeGlsl, CommittedFileEqualsTheCookerOutput) {
  const std::string path = std::string(GLIM_SOURCE_DIR) + "/shaders_gles2/skin_fit.glsl";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::stringstream committed;
  committed << in.rdbuf();

  FitOptions options;
  options.convention = SkinConvention::Glim;
  const std::string generated = runtimeSkinFitGlsl(fitSkinApproximation(dEonLuebkeProfile(), options));
  EXPECT_EQ(committed.str(), generated)
      << path << " is not what the cooker generates from the current profile and fit; regenerate it with\n"
      << "  cmake --build build --target glim-skin-lut && build/bin/glim-skin-lut --runtime-glsl " << path;
}

TEST(SkinRuntimeGlsl, ClampsItsInputsLikeTheCppEvaluators) {
  const std::string text = runtimeSkinFitGlsl(handFit());
  EXPECT_NE(text.find("clamp(ndotl, -1.0, 1.0)"), std::string::npos);
  // Both functions clamp the curvature before 1 / (c 0.4375 + 0.0625), which
  // divides by zero at c = -1/7.
  size_t first = text.find("clamp(curvature, 0.0, 1.0)");
  ASSERT_NE(first, std::string::npos);
  EXPECT_NE(text.find("clamp(curvature, 0.0, 1.0)", first + 1), std::string::npos);
}

TEST(SkinRuntimeLut, TexelCentresHoldTheExactTermQuantised) {
  EXPECT_DOUBLE_EQ(runtimeLutNdotl(0, 64), -1.0 + 1.0 / 64.0);
  EXPECT_DOUBLE_EQ(runtimeLutNdotl(63, 64), 1.0 - 1.0 / 64.0);
  EXPECT_DOUBLE_EQ(runtimeLutCurvature(0, 64), 0.5 / 64.0);
  EXPECT_DOUBLE_EQ(runtimeLutCurvature(63, 64), 63.5 / 64.0);
  RuntimeLutOptions options;
  options.width = 17;
  options.height = 9;
  const RuntimeLut lut = buildRuntimeDirectLut(dEonLuebkeProfile(), options);
  ASSERT_EQ(lut.width, 17u);
  ASSERT_EQ(lut.height, 9u);
  ASSERT_EQ(lut.rgba.size(), 17u * 9u * 4u);
  for (int j = 0; j < 9; ++j) {
    const double r = radiusFromCurvature(runtimeLutCurvature(j, 9));
    for (int i = 0; i < 17; ++i) {
      // The reference at the tight default tolerance; the LUT is built at 1e-8.
      const glm::dvec3 exact = integrateDirect(dEonLuebkeProfile(), SkinConvention::Glim, runtimeLutNdotl(i, 17), r);
      const size_t t = size_t(j) * 17 + size_t(i);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(lut.direct[t * 3 + size_t(c)], exact[c], 1e-6) << i << ", " << j;
        EXPECT_NEAR(lut.rgba[t * 4 + size_t(c)] / 255.0, exact[c], 0.5 / 255.0 + 1e-6) << i << ", " << j;
      }
      EXPECT_EQ(lut.rgba[t * 4 + 3], 255);
    }
  }
}

}  // namespace
}  // namespace glim::cook::skin
