#include "cooker/skin/approximation_error.h"

#include <cmath>

namespace glim::cook::skin {
namespace {

struct Accumulator {
  glm::dvec3 max{0.0};
  glm::dvec3 sum{0.0};
  size_t count = 0;
  void add(const glm::dvec3& approx, const glm::dvec3& exact) {
    const glm::dvec3 e = glm::abs(approx - exact);
    max = glm::max(max, e);
    sum += e;
    ++count;
  }
  ChannelError result() const { return {max, count ? sum / double(count) : glm::dvec3(0.0)}; }
};

}  // namespace

ApproximationError measureApproximationError(const SkinFit& fit, const ReferenceSamples& reference) {
  Accumulator direct, zh0, zh1;
  const SampleGrid& g = reference.grid;
  for (size_t j = 0; j < g.radiiMm.size(); ++j) {
    const float c = float(curvatureFromRadius(g.radiiMm[j]));
    for (size_t i = 0; i < g.ndotl.size(); ++i) {
      direct.add(glm::dvec3(evalDirectApprox(fit, float(g.ndotl[i]), c)), reference.directAt(j, i));
    }
    const ZonalApprox z = evalIndirectApprox(fit, c);
    zh0.add(glm::dvec3(z.zh0), reference.zonal[j].zh0);
    zh1.add(glm::dvec3(z.zh1), reference.zonal[j].zh1);
  }
  return {direct.result(), zh0.result(), zh1.result()};
}

}  // namespace glim::cook::skin
