// Bake options for tests that need a whole bake but not its accuracy: small captures, one bounce,
// a coarse atlas, a small shadow map and environment. Tests override what they measure.
#pragma once

#include "cooker/plan/bake_options.h"

namespace glim::test {

inline cook::BakeOptions fastBakeOptions() {
  cook::BakeOptions o;
  o.cubeResolution = 8;
  o.bounces = 1;
  o.texelsPerMeter = 2.0f;
  o.shadowMapResolution = 512;
  o.pack.environmentSize = 16;
  o.pack.environmentSamples = 64;
  return o;
}

}  // namespace glim::test
