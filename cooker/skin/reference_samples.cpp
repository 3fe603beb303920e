#include "cooker/skin/reference_samples.h"

namespace glim::cook::skin {

SampleGrid designErrorGrid() {
  SampleGrid g;
  for (int r = 2; r <= 16; ++r) g.radiiMm.push_back(r);
  for (int i = 0; i <= 20; ++i) g.ndotl.push_back(-1.0 + 0.1 * i);
  return g;
}

SampleGrid uniformCurvatureGrid(int radii, int ndotls) {
  SampleGrid g;
  for (int j = 0; j < radii; ++j) {
    const double c = radii > 1 ? double(j) / (radii - 1) : 0.0;
    g.radiiMm.push_back(radiusFromCurvature(c));
  }
  for (int i = 0; i < ndotls; ++i) {
    g.ndotl.push_back(ndotls > 1 ? -1.0 + 2.0 * i / (ndotls - 1) : 0.0);
  }
  return g;
}

SampleGrid uniformRadiusGrid(int radii, int ndotls) {
  SampleGrid g = uniformCurvatureGrid(1, ndotls);
  g.radiiMm.clear();
  for (int j = 0; j < radii; ++j) {
    g.radiiMm.push_back(radii > 1 ? kMinRadiusMm + (kMaxRadiusMm - kMinRadiusMm) * j / (radii - 1)
                                  : kMinRadiusMm);
  }
  return g;
}

ReferenceSamples sampleReference(const SkinProfile& profile, SkinConvention convention,
                                 const SampleGrid& grid, const QuadratureOptions& options) {
  ReferenceSamples s;
  s.convention = convention;
  s.grid = grid;
  s.direct.reserve(grid.radiiMm.size() * grid.ndotl.size());
  for (double r : grid.radiiMm) {
    for (double nl : grid.ndotl) s.direct.push_back(integrateDirect(profile, convention, nl, r, options));
    s.zonal.push_back(integrateIndirect(profile, convention, r, options));
  }
  return s;
}

}  // namespace glim::cook::skin
