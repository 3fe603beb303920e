#include "cooker/skin/profile.h"

#include <cmath>
#include <numbers>

namespace glim::cook::skin {

const char* conventionName(SkinConvention convention) {
  return convention == SkinConvention::Glim ? "glim" : "penner";
}

SkinProfile dEonLuebkeProfile() {
  SkinProfile p;
  p.gaussians = {
      {0.0064, {0.233, 0.455, 0.649}}, {0.0484, {0.100, 0.336, 0.344}},
      {0.187, {0.118, 0.198, 0.0}},    {0.567, {0.113, 0.007, 0.007}},
      {1.99, {0.358, 0.004, 0.0}},     {7.41, {0.078, 0.0, 0.0}},
  };
  return p;
}

glm::dvec3 evalProfile(const SkinProfile& profile, SkinConvention convention, double distanceMm) {
  const double d2 = distanceMm * distanceMm;
  glm::dvec3 sum(0.0);
  for (const SkinGaussian& g : profile.gaussians) {
    if (convention == SkinConvention::Glim) {
      sum += g.weight * (std::exp(-d2 / (2.0 * g.variance)) / (2.0 * std::numbers::pi * g.variance));
    } else {
      const double v = g.variance * 1.414;  // Penner's widening, as published
      sum += g.weight * (std::exp(-d2 / (2.0 * v)) / std::sqrt(2.0 * std::numbers::pi * v));
    }
  }
  return sum;
}

double ringHalfAngle(SkinConvention convention) {
  return convention == SkinConvention::Glim ? std::numbers::pi : 0.5 * std::numbers::pi;
}

}  // namespace glim::cook::skin
