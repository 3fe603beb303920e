#include "cooker/radiosity/bounce_convergence.h"

#include <algorithm>
#include <cmath>

namespace glim::cook {

TailEstimate estimateTail(const std::vector<double>& increments) {
  TailEstimate t;
  if (increments.size() < size_t(kTailWindow)) {
    t.why = "fewer than four bounces";
    return t;
  }
  const double* h = increments.data() + increments.size() - kTailWindow;
  for (int k = 0; k < kTailWindow; ++k)
    if (!(h[k] > 0.0)) {
      t.why = "a bounce carried no light";
      return t;
    }
  const double r1 = h[1] / h[0], r2 = h[2] / h[1], r3 = h[3] / h[2];
  if (!(r1 < 1.0 && r2 < 1.0 && r3 < 1.0)) {
    t.why = "the increments do not shrink";
    return t;
  }
  if (r3 > r2 + kRatioNoise) {
    // A rising ratio (light still reaching new places, parts decaying at different rates):
    // the last ratio says nothing about the ones to come.
    t.why = "the ratio is rising";
    return t;
  }
  const double d1 = std::abs(r2 - r1), d2 = std::abs(r3 - r2);
  if (d2 > kMaxRatioChange) {
    t.why = "the ratio is unstable";
    return t;
  }
  const double q = d1 > 0.0 ? d2 / d1 : d2 > 0.0 ? 1.0 : 0.0;
  if (d2 > kRatioNoise && q > kMaxSettleRate) {
    t.why = "the ratio is not settling";
    return t;
  }
  const double qc = std::min(q, kMaxSettleRate);
  const double D = std::max(d2, kRatioFloor) * std::max(1.0, qc / (1.0 - qc));
  if (!(r3 + D < 1.0)) {
    t.why = "the ratio is too close to 1";
    return t;
  }
  t.extrapolate = true;
  t.ratio = r3;
  t.tailFactor = r3 / (1.0 - r3);
  t.boundFactor = D / ((1.0 - r3) * (1.0 - r3 - D));
  return t;
}

double laterPassShare(double laterPassRays, double previousEnergy, double directEnergy) {
  if (!(laterPassRays < 1.0)) return 1.0;
  const double relative = directEnergy > 0.0 ? previousEnergy / directEnergy : 1.0;
  return std::clamp(laterPassRays * relative, 1.0 / 16.0, 1.0);
}

int laterPassResolution(int first, double share) {
  if (!(share < 1.0)) return first;
  const int floor = std::min(first, std::max(4, (first + 3) / 4));
  return std::clamp(int(std::lround(double(first) * std::sqrt(share))), floor, first);
}

}  // namespace glim::cook
