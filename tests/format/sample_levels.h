// Levels built in code for the format tests and the fuzz seeds: every section
// filled, every encoding choice (float / unorm16 positions, 16 / 32-bit indices,
// every optional stream) used at least once. Deterministic for a given seed.
#pragma once

#include <cstdint>

#include "runtime/format/level.h"

namespace glim::testing {

// All sections, small (a few KiB) so fuzzing mutates it quickly.
format::Level makeFullLevel(uint32_t seed = 1);
// Just one mesh, one instance: the smallest level that draws something.
format::Level makeMinimalLevel();

}  // namespace glim::testing
