// Chooses a level's lightmap luma range from its data: a high percentile of the
// texels' L0 luma, so that one emitter 1e5 times brighter than the rest cannot
// squash every other texel into the lowest code (it clips instead, and is counted).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace glim::cook {

struct LumaRangeOptions {
  double percentile = 0.995;  // fraction of texels that must fit unclipped
  double headroom = 1.25;     // margin above that percentile
  float minimum = 1e-4f;      // never a zero or denormal range
  float fixed = 0.0f;         // > 0: this range, whatever the data (the seam stitch keeps the baked lighting's)
};

// `l0` = the L0 luma of every valid texel (order irrelevant; non-finite values ignored).
inline float chooseLumaRange(std::vector<float> l0, const LumaRangeOptions& o = {}) {
  if (o.fixed > 0.0f && std::isfinite(o.fixed)) return o.fixed;
  l0.erase(std::remove_if(l0.begin(), l0.end(), [](float v) { return !std::isfinite(v) || v < 0.0f; }),
           l0.end());
  if (l0.empty()) return o.minimum;
  double p = std::clamp(o.percentile, 0.0, 1.0);
  size_t k = std::min(l0.size() - 1, static_cast<size_t>(std::ceil(p * double(l0.size()))) - (p > 0 ? 1 : 0));
  std::nth_element(l0.begin(), l0.begin() + static_cast<std::ptrdiff_t>(k), l0.end());
  double range = double(l0[k]) * o.headroom;
  return static_cast<float>(std::max(range, double(o.minimum)));
}

}  // namespace glim::cook
