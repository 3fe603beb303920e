// The exact pre-integrated terms sampled on a (radius, N.L) grid: what the
// fit is fitted to and what its errors are measured against.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "cooker/skin/pre_integration.h"
#include "cooker/skin/profile.h"

namespace glim::cook::skin {

struct SampleGrid {
  std::vector<double> radiiMm;  // ring radii, each in [2, 16]
  std::vector<double> ndotl;    // N.L values in [-1, 1]
};

// The grid the hand fit's quoted errors are on (docs/skin.md "The hand fit against its quoted numbers"): r = 2, 3, ..., 16 mm and
// 21 values of N.L (-1, -0.9, ..., 1).
SampleGrid designErrorGrid();

// A denser grid: `radii` radii uniform in 1/r (uniform in the curvature
// parameter, as the runtime samples it) and `ndotls` N.L values uniform in [-1, 1].
SampleGrid uniformCurvatureGrid(int radii, int ndotls);

// `radii` radii uniform in r over [2, 16] and `ndotls` N.L values uniform in [-1, 1].
SampleGrid uniformRadiusGrid(int radii, int ndotls);

struct ReferenceSamples {
  SkinConvention convention = SkinConvention::Glim;
  SampleGrid grid;
  std::vector<glm::dvec3> direct;  // [radius index * ndotl count + ndotl index]
  std::vector<ZonalCoefficients> zonal;  // per radius
  const glm::dvec3& directAt(size_t radius, size_t ndotl) const {
    return direct[radius * grid.ndotl.size() + ndotl];
  }
};

ReferenceSamples sampleReference(const SkinProfile& profile, SkinConvention convention,
                                 const SampleGrid& grid, const QuadratureOptions& options = {});

}  // namespace glim::cook::skin
