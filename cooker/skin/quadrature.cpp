#include "cooker/skin/quadrature.h"

#include <algorithm>
#include <cmath>

namespace glim::cook::skin {
namespace {

// Kronrod 15-point nodes (non-negative half) and weights; the odd-indexed
// nodes are the Gauss 7-point nodes. Values from QUADPACK (dqk15).
constexpr double kNodes[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kKronrod[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGauss[4] = {  // weights of the G7 nodes kNodes[1], [3], [5], [7]
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  glm::dvec3 value;
  double error;
};

Piece gaussKronrod(const RgbIntegrand& f, double a, double b, long& evaluations) {
  const double centre = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  glm::dvec3 kronrod(0.0);
  glm::dvec3 gauss(0.0);
  const glm::dvec3 fc = f(centre);
  kronrod += kKronrod[7] * fc;
  gauss += kGauss[3] * fc;
  evaluations += 1;
  for (int i = 0; i < 7; ++i) {
    const double dx = half * kNodes[i];
    const glm::dvec3 sum = f(centre - dx) + f(centre + dx);
    evaluations += 2;
    kronrod += kKronrod[i] * sum;
    if (i % 2 == 1) gauss += kGauss[i / 2] * sum;
  }
  kronrod *= half;
  gauss *= half;
  const glm::dvec3 diff = glm::abs(kronrod - gauss);
  return {kronrod, std::max(diff.x, std::max(diff.y, diff.z))};
}

void integrateInterval(const RgbIntegrand& f, double a, double b, double tolerance,
                       int depthLeft, QuadratureResult& out) {
  const Piece piece = gaussKronrod(f, a, b, out.evaluations);
  if (piece.error <= tolerance || depthLeft == 0 || b - a < 1e-15) {
    out.value += piece.value;
    out.errorEstimate += piece.error;
    return;
  }
  const double mid = 0.5 * (a + b);
  // Halving the tolerance keeps the total bounded by the caller's request
  // per breakpoint interval.
  integrateInterval(f, a, mid, 0.5 * tolerance, depthLeft - 1, out);
  integrateInterval(f, mid, b, 0.5 * tolerance, depthLeft - 1, out);
}

}  // namespace

std::vector<double> gradedBreakpoints(double at, double extent, int levels) {
  std::vector<double> out{at};
  double step = extent;
  for (int k = 1; k <= levels; ++k) {
    step *= 0.5;
    out.push_back(at - step);
    out.push_back(at + step);
  }
  return out;
}

QuadratureResult integrateAdaptive(const RgbIntegrand& f, double a, double b,
                                   std::vector<double> breakpoints,
                                   const QuadratureOptions& options) {
  QuadratureResult out;
  if (!(b > a)) return out;
  std::vector<double> edges{a};
  std::sort(breakpoints.begin(), breakpoints.end());
  for (double p : breakpoints) {
    if (p > edges.back() && p < b) edges.push_back(p);
  }
  edges.push_back(b);
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    integrateInterval(f, edges[i], edges[i + 1], options.absTolerance, options.maxDepth, out);
  }
  return out;
}

}  // namespace glim::cook::skin
