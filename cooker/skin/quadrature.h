// Adaptive Gauss-Kronrod (G7/K15) quadrature of RGB integrands, used by the
// skin pre-integration. The integrands have narrow peaks (the thinnest skin
// Gaussian is ~0.005 rad wide on an r = 16 mm ring) and kinks (the clamp of
// the cosine), so callers pass those points as breakpoints and the interval
// bisection does the rest. See docs/skin.md, "Integration".
#pragma once

#include <functional>
#include <vector>

#include <glm/glm.hpp>

namespace glim::cook::skin {

struct QuadratureOptions {
  double absTolerance = 1e-12;  // per interval, on the largest channel
  int maxDepth = 40;            // bisection depth limit per breakpoint interval
};

struct QuadratureResult {
  glm::dvec3 value{0.0};
  double errorEstimate = 0.0;  // sum of |K15 - G7| over the accepted intervals
  long evaluations = 0;
};

using RgbIntegrand = std::function<glm::dvec3(double)>;

// Integrates f over [a, b]; breakpoints inside (a, b) split the domain first
// (points outside or unsorted are handled). Like any sampling rule, a feature
// much narrower than the interval it sits in can fall between the nodes and
// be missed entirely: grade the breakpoints towards known peaks.
//
// Breakpoints at `at` +- `extent` * 2^-k, k = 1..levels: intervals that shrink
// geometrically towards a peak at `at`, so a peak of any width down to
// extent * 2^-levels is sampled (levels = 24 costs ~50 intervals).
std::vector<double> gradedBreakpoints(double at, double extent, int levels);
QuadratureResult integrateAdaptive(const RgbIntegrand& f, double a, double b,
                                   std::vector<double> breakpoints = {},
                                   const QuadratureOptions& options = {});

}  // namespace glim::cook::skin
