// Max and mean absolute error of a SkinFit against reference samples, per
// RGB channel, for the direct term and the two zonal coefficients.
#pragma once

#include <glm/glm.hpp>

#include "cooker/skin/approximation.h"
#include "cooker/skin/reference_samples.h"

namespace glim::cook::skin {

struct ChannelError {
  glm::dvec3 max{0.0};
  glm::dvec3 mean{0.0};
};

struct ApproximationError {
  ChannelError direct;
  ChannelError zh0;
  ChannelError zh1;
};

ApproximationError measureApproximationError(const SkinFit& fit, const ReferenceSamples& reference);

}  // namespace glim::cook::skin
