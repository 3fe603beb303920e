#include "cooker/skin/pre_integration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace glim::cook::skin {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kY0 = 0.282094791773878;   // 1 / (2 sqrt(pi))
constexpr double kY1 = 0.488602511902920;   // sqrt(3 / (4 pi))

// The profile seen along the ring: a point at angle x from the lit point lies
// at chord distance 2 r |sin(x/2)|.
glm::dvec3 ringProfile(const SkinProfile& profile, SkinConvention convention, double radiusMm,
                       double x) {
  return evalProfile(profile, convention, 2.0 * radiusMm * std::abs(std::sin(0.5 * x)));
}

// The profile peaks at x = 0 with an angular width of sqrt(v_min) / r (the
// thinnest Gaussian): breakpoints graded towards 0 down to a quarter of that
// make sure the nodes find it.
std::vector<double> peakBreakpoints(const SkinProfile& profile, double radiusMm, double halfAngle) {
  double vMin = std::numeric_limits<double>::infinity();
  for (const SkinGaussian& g : profile.gaussians) vMin = std::min(vMin, g.variance);
  const double finest = 0.25 * std::sqrt(std::isfinite(vMin) ? vMin : 1.0) / radiusMm;
  const int levels = std::clamp(int(std::ceil(std::log2(halfAngle / finest))), 1, 40);
  return gradedBreakpoints(0.0, halfAngle, levels);
}

glm::dvec3 ringWeight(const SkinProfile& profile, SkinConvention convention, double radiusMm,
                      const QuadratureOptions& options) {
  const double h = ringHalfAngle(convention);
  auto f = [&](double x) { return ringProfile(profile, convention, radiusMm, x); };
  return 2.0 * integrateAdaptive(f, 0.0, h, peakBreakpoints(profile, radiusMm, h), options).value;  // R is even in x
}

// Int_0^pi max(0, cos(theta + x)) g_l(theta) d theta in closed form, with
// g_0 = sin theta and g_1 = cos theta sin theta, for x in [-pi, pi].
double clampedCosineMoment(int l, double x) {
  auto antiderivative = [&](double t) {
    if (l == 0) return -std::cos(2.0 * t + x) / 4.0 - t * std::sin(x) / 2.0;
    return -std::cos(3.0 * t + x) / 12.0 - std::cos(t - x) / 4.0;
  };
  double sum = 0.0;
  // cos(theta + x) > 0 for theta + x in (-pi/2, pi/2) ...
  const double lo = std::max(0.0, -0.5 * kPi - x);
  const double hi = std::min(kPi, 0.5 * kPi - x);
  if (hi > lo) sum += antiderivative(hi) - antiderivative(lo);
  // ... and in (3 pi/2, 5 pi/2), reached when x > pi/2.
  if (x > 0.5 * kPi) sum += antiderivative(kPi) - antiderivative(1.5 * kPi - x);
  return sum;
}

}  // namespace

double clampRadius(double radiusMm) {
  if (std::isnan(radiusMm)) return kMaxRadiusMm;
  return std::clamp(radiusMm, kMinRadiusMm, kMaxRadiusMm);
}

double radiusFromCurvature(double curvature) {
  const double c = std::isnan(curvature) ? 0.0 : std::clamp(curvature, 0.0, 1.0);
  return 1.0 / (c * (0.5 - 0.0625) + 0.0625);
}

double curvatureFromRadius(double radiusMm) {
  return (1.0 / clampRadius(radiusMm) - 0.0625) / (0.5 - 0.0625);
}

glm::dvec3 integrateDirectRing(const SkinProfile& profile, SkinConvention convention, double ndotl,
                               double radiusMm, const QuadratureOptions& options) {
  const double cosTheta = std::clamp(std::isnan(ndotl) ? 0.0 : ndotl, -1.0, 1.0);
  const double r = radiusMm;
  if (!(r > 0.0) || !std::isfinite(r)) return glm::dvec3(std::max(0.0, cosTheta));
  const double theta = std::acos(cosTheta);
  const double h = ringHalfAngle(convention);
  auto f = [&](double x) {
    const double light = std::max(0.0, std::cos(theta + x));
    return light * ringProfile(profile, convention, r, x);
  };
  // Breakpoints: the profile's peak and every kink of the clamped cosine.
  std::vector<double> breaks = peakBreakpoints(profile, r, h);
  breaks.insert(breaks.end(), {0.5 * kPi - theta, -0.5 * kPi - theta, 1.5 * kPi - theta,
                               -1.5 * kPi - theta});
  const glm::dvec3 lit = integrateAdaptive(f, -h, h, breaks, options).value;
  return lit / ringWeight(profile, convention, r, options);
}

glm::dvec3 integrateDirect(const SkinProfile& profile, SkinConvention convention, double ndotl,
                           double radiusMm, const QuadratureOptions& options) {
  return integrateDirectRing(profile, convention, ndotl, clampRadius(radiusMm), options);
}

ZonalCoefficients integrateIndirectRing(const SkinProfile& profile, SkinConvention convention,
                                        double radiusMm, const QuadratureOptions& options) {
  const double r = radiusMm;
  if (!(r > 0.0) || !std::isfinite(r)) {
    return {glm::dvec3(kLambertZH0), glm::dvec3(kLambertZH1)};
  }
  // Swapping the order of integration, the theta integral of the clamped
  // cosine against P_l is closed form; only the ring integral is numeric.
  const double h = ringHalfAngle(convention);
  auto moment0 = [&](double x) {
    return clampedCosineMoment(0, x) * ringProfile(profile, convention, r, x);
  };
  auto moment1 = [&](double x) {
    return clampedCosineMoment(1, x) * ringProfile(profile, convention, r, x);
  };
  std::vector<double> breaks = peakBreakpoints(profile, r, h);
  breaks.insert(breaks.end(), {-0.5 * kPi, 0.5 * kPi});
  const glm::dvec3 w = ringWeight(profile, convention, r, options);
  ZonalCoefficients out;
  out.zh0 = 2.0 * kPi * kY0 * integrateAdaptive(moment0, -h, h, breaks, options).value / w;
  out.zh1 = 2.0 * kPi * kY1 * integrateAdaptive(moment1, -h, h, breaks, options).value / w;
  return out;
}

ZonalCoefficients integrateIndirect(const SkinProfile& profile, SkinConvention convention,
                                    double radiusMm, const QuadratureOptions& options) {
  return integrateIndirectRing(profile, convention, clampRadius(radiusMm), options);
}

}  // namespace glim::cook::skin
