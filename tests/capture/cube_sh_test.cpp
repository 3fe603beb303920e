// Cube -> SH projection against closed-form projections of analytic functions.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "cooker/capture/cube_sh.h"

namespace {

using glim::cook::CubeLayout;
using glim::cook::makeCubeLayout;
using glim::cook::projectCubeToSh;
constexpr double kPi = 3.14159265358979323846;
const double Y0 = glim::math::kShY0, Y1 = glim::math::kShY1;

using Fn = std::function<double(glm::dvec3)>;

// One sample through each texel centre, as the capture's one ray per cube texel.
std::array<double, 4> project(const CubeLayout& layout, const Fn& f) {
  std::vector<double> v(layout.texelCount());
  for (size_t k = 0; k < v.size(); ++k) v[k] = f(glm::dvec3(layout.centres[k]));
  return projectCubeToSh(layout, v.data());
}

void expectRelative(const std::array<double, 4>& got, const std::array<double, 4>& want, double tol) {
  double scale = 0.0;
  for (double w : want) scale = std::max(scale, std::fabs(w));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], tol * scale) << "coefficient " << i;
}

TEST(CubeSh, WeightsSumToFourPiAndDirectionsAreUnit) {
  for (int n : {1, 2, 7, 32}) {
    CubeLayout layout = makeCubeLayout(n);
    double omega = 0.0;
    glm::dvec3 first(0.0);
    for (size_t k = 0; k < layout.texelCount(); ++k) {
      omega += layout.weights[k][0] / Y0;
      first += glm::dvec3(layout.weights[k][3], layout.weights[k][1], layout.weights[k][2]);
      ASSERT_NEAR(glm::length(layout.centres[k]), 1.0f, 1e-6f);
    }
    EXPECT_NEAR(omega, 4.0 * kPi, 1e-12) << "n=" << n;
    EXPECT_NEAR(glm::length(first), 0.0, 1e-12) << "n=" << n;
  }
}

TEST(CubeSh, ConstantProjectsExactly) {
  CubeLayout layout = makeCubeLayout(32);
  expectRelative(project(layout, [](glm::dvec3) { return 1.0; }), {4.0 * kPi * Y0, 0, 0, 0}, 1e-12);
}

TEST(CubeSh, LinearFunctionsMatchClosedFormWithin1e4AtN32) {
  // ∫ d_axis · Y1 d_axis dω = Y1 · 4π/3.
  CubeLayout layout = makeCubeLayout(32);
  const double c = Y1 * 4.0 * kPi / 3.0;
  expectRelative(project(layout, [](glm::dvec3 d) { return d.x; }), {0, 0, 0, c}, 1e-4);
  expectRelative(project(layout, [](glm::dvec3 d) { return d.y; }), {0, c, 0, 0}, 1e-4);
  expectRelative(project(layout, [](glm::dvec3 d) { return d.z; }), {0, 0, c, 0}, 1e-4);
  expectRelative(project(layout, [](glm::dvec3 d) { return 2.0 + d.x - 0.5 * d.z; }),
                 {2.0 * 4.0 * kPi * Y0, 0, -0.5 * c, c}, 1e-4);
}

std::array<double, 4> lobeClosedForm(glm::dvec3 a) {
  // max(0, d·a): L0 = π·Y0, L1 = (2π/3)·Y1·a.
  const double k1 = 2.0 * kPi / 3.0 * Y1;
  return {kPi * Y0, k1 * a.y, k1 * a.z, k1 * a.x};
}

TEST(CubeSh, ClampedCosineLobeMatchesClosedFormWithin1e4AtN32) {
  CubeLayout layout = makeCubeLayout(32);
  for (glm::dvec3 a : {glm::normalize(glm::dvec3(0.3, 0.8, -0.5)), glm::normalize(glm::dvec3(0.2, 0.3, 0.9)),
                       glm::normalize(glm::dvec3(-0.9, 0.1, 0.42)), glm::normalize(glm::dvec3(0.6, -0.7, 0.25))}) {
    expectRelative(project(layout, [a](glm::dvec3 d) { return std::max(0.0, glm::dot(d, a)); }),
                   lobeClosedForm(a), 1e-4);
  }
}

TEST(CubeSh, LobeAboutACubeAxisIsTheMidpointWorstCase) {
  // The lobe's kink (the plane d·a = 0) then runs along texel edges, where the midpoint
  // rule errs by (h²/24)·(jump of the derivative): 3.2e-4 at N = 32, falling as h².
  glm::dvec3 a(0, 1, 0);
  auto lobe = [a](glm::dvec3 d) { return std::max(0.0, glm::dot(d, a)); };
  double want = lobeClosedForm(a)[0];
  double e32 = std::fabs(project(makeCubeLayout(32), lobe)[0] - want) / want;
  double e64 = std::fabs(project(makeCubeLayout(64), lobe)[0] - want) / want;
  EXPECT_LT(e32, 4e-4);
  EXPECT_NEAR(e32 / e64, 4.0, 0.2);  // second order
  expectRelative(project(makeCubeLayout(32), lobe), lobeClosedForm(a), 4e-4);
  // Also aligned with the grid: about a cube diagonal the kink runs through texel corners;
  // nearly axis-aligned, it runs almost along texel rows.
  for (glm::dvec3 b : {glm::normalize(glm::dvec3(1, 1, 1)), glm::normalize(glm::dvec3(0.05, -1, 0.2))}) {
    expectRelative(project(makeCubeLayout(32), [b](glm::dvec3 d) { return std::max(0.0, glm::dot(d, b)); }),
                   lobeClosedForm(b), 4e-4);
  }
}

TEST(CubeSh, RgbProjectionEqualsScalarPerChannel) {
  CubeLayout layout = makeCubeLayout(8);
  std::vector<glm::vec3> rgb(layout.texelCount());
  std::vector<double> g(layout.texelCount());
  for (size_t k = 0; k < rgb.size(); ++k) {
    glm::vec3 d = layout.centres[k];
    rgb[k] = glm::vec3(1.0f, std::max(0.0f, d.y), 0.25f + 0.25f * d.x);
    g[k] = rgb[k].g;
  }
  auto sh = projectCubeToSh(layout, rgb.data());
  auto gs = projectCubeToSh(layout, g.data());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(sh.c[i].g, gs[i], 1e-6);
}

}  // namespace
