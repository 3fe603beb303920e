// How far one bake's lightmap lies from another's of the same atlas, texel by texel: the
// relative error of the irradiance luma at every valid texel of the reference. Used where a
// test or a benchmark compares a bake against the plain series run to convergence.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cooker/bake/bake_level.h"
#include "cooker/radiosity/radiosity.h"
#include "runtime/math/color.h"

namespace glim::test {

struct RelativeError {
  size_t texels = 0;   // valid texels of the reference with light
  double rms = 0.0;    // of got/want − 1 per texel
  double worst = 0.0;  // largest |got/want − 1|
  double mean = 0.0;   // mean of got/want − 1
  double total = 0.0;  // Σ got / Σ want − 1
};

inline RelativeError relativeIrradianceError(const cook::BakeDetail& got, const cook::BakeDetail& want) {
  const auto g = cook::accumulatedIrradiance(got.lighting, got.texels);
  const auto w = cook::accumulatedIrradiance(want.lighting, want.texels);
  RelativeError e;
  double sq = 0.0, sum = 0.0, sumGot = 0.0, sumWant = 0.0;
  for (size_t pg = 0; pg < w.size(); ++pg)
    for (size_t i = 0; i < w[pg].size(); ++i) {
      const double lw = math::luma(w[pg][i]), lg = math::luma(g[pg][i]);
      if (!want.texels.pages[pg].texels[i].valid() || !(lw > 0.0)) continue;
      const double r = lg / lw - 1.0;
      sq += r * r;
      sum += r;
      e.worst = std::max(e.worst, std::abs(r));
      sumGot += lg;
      sumWant += lw;
      ++e.texels;
    }
  if (e.texels) {
    e.rms = std::sqrt(sq / double(e.texels));
    e.mean = sum / double(e.texels);
  }
  e.total = sumWant > 0.0 ? sumGot / sumWant - 1.0 : 0.0;
  return e;
}

}  // namespace glim::test
