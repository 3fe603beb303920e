#include "cooker/radiosity/bounce_convergence.h"

#include <algorithm>
#include <cmath>

namespace glim::cook {

TailEstimate estimateTail(const std::vector<double>& increments, double ceiling) {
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
  const double d1 = std::abs(r2 - r1), d2 = std::abs(r3 - r2);
  if (d2 > kMaxRatioChange) {
    t.why = "the ratio is unstable";
    return t;
  }
  const double q = d1 > 0.0 ? d2 / d1 : d2 > 0.0 ? 1.0 : 0.0;
  // A rising ratio (light still reaching new places, parts decaying at different rates): the
  // last ratio says nothing about the ones to come — unless the scene's ceiling bounds them.
  const char* refusal = r3 > r2 + kRatioNoise                        ? "the ratio is rising"
                        : d2 > kRatioNoise && q > kMaxSettleRate ? "the ratio is not settling"
                                                                   : nullptr;
  if (refusal) {
    // The last ratio may sit above the ceiling by the sums' noise, not by more.
    if (!(ceiling > 0.0 && ceiling < 1.0 && r3 <= ceiling + kRatioNoise && ceiling - r3 <= kMaxRatioChange)) {
      t.why = refusal;
      return t;
    }
    const double lo = std::max(0.0, r3 - std::max(d2, kRatioFloor)), hi = std::max(ceiling, r3);
    t.extrapolate = true;
    t.underCeiling = true;
    t.ratio = r3;
    t.ratioHigh = hi;
    t.tailFactor = r3 / (1.0 - r3);
    t.boundFactor = std::max(hi / (1.0 - hi) - t.tailFactor, t.tailFactor - lo / (1.0 - lo));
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
  t.ratioHigh = r3 + D;
  t.tailFactor = r3 / (1.0 - r3);
  t.boundFactor = D / ((1.0 - r3) * (1.0 - r3 - D));
  return t;
}

std::vector<TailEstimate> estimateSceneTails(const std::vector<std::vector<double>>& series) {
  std::vector<TailEstimate> out(series.size());
  double ceiling = 0.0;
  for (size_t g = 0; g < series.size(); ++g) {
    out[g] = estimateTail(series[g]);
    if (out[g].extrapolate) ceiling = std::max(ceiling, out[g].ratioHigh);
  }
  if (ceiling > 0.0)
    for (size_t g = 0; g < series.size(); ++g)
      if (!out[g].extrapolate) {
        const TailEstimate under = estimateTail(series[g], ceiling);
        if (under.extrapolate) out[g] = under;
      }
  return out;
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
