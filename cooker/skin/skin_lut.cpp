#include "cooker/skin/skin_lut.h"

#include <algorithm>

namespace glim::cook::skin {

SkinLut buildSkinLut(const SkinProfile& profile, SkinConvention convention,
                     const SkinLutOptions& options) {
  const int columns = std::max(options.ndotlSamples, 2);
  const int rows = std::max(options.curvatureSamples, 2);
  return sampleReference(profile, convention, uniformCurvatureGrid(rows, columns),
                         options.quadrature);
}

}  // namespace glim::cook::skin
