// SH L1 basics against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/math/sh.h"

namespace {

using glim::math::Sh1;
using glim::math::shIrradiance;

constexpr double kPi = 3.14159265358979323846;

TEST(ShL1, ConstantRadianceGivesPiTimesLIrradianceInEveryDirection) {
  const float L = 2.5f;
  Sh1 s;
  s.c[0] = float(L * 4.0 * kPi * glim::math::kShY0);  // projection of a constant
  for (glm::vec3 n : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, -2, 3))}) {
    EXPECT_NEAR(shIrradiance(s, n), kPi * L, 1e-5 * kPi * L);
  }
}

TEST(ShL1, LinearFunctionProjectsToItsBand) {
  // f(d) = d.y has L1 coefficient c1 = 4pi/3 * Y1 / ... : integral of y * Y1*y over the sphere = Y1*4pi/3.
  Sh1 s;
  s.c[1] = float(glim::math::kShY1 * 4.0 * kPi / 3.0);
  // Evaluating reconstructs f exactly (it is in the span of the basis).
  EXPECT_NEAR(glim::math::shEvaluate(s, glm::vec3(0, 1, 0)), 1.0, 1e-6);
  EXPECT_NEAR(glim::math::shEvaluate(s, glm::vec3(0, -1, 0)), -1.0, 1e-6);
  EXPECT_NEAR(glim::math::shEvaluate(s, glm::vec3(1, 0, 0)), 0.0, 1e-6);
}

TEST(ShL1, IrradianceConstantsAreTheCosineLobeConvolution) {
  EXPECT_NEAR(glim::math::kShIrradiance0, kPi * glim::math::kShY0, 1e-12);
  EXPECT_NEAR(glim::math::kShIrradiance1, 2.0 * kPi / 3.0 * glim::math::kShY1, 1e-12);
  EXPECT_NEAR(glim::math::kShIrradiance0, 0.886227, 1e-6);
  EXPECT_NEAR(glim::math::kShIrradiance1, 1.023327, 1e-6);
}

}  // namespace
