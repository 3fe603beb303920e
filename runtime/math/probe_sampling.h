// Run-time irradiance-volume lookup (docs/probes.md "Interpolation"): what the
// renderer calls once per dynamic (or probe-lit static) object, on the CPU, to get
// the SH uniforms and the static shadow value for that object's position.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "runtime/format/level.h"
#include "runtime/math/sh.h"

namespace glim::math {

struct ProbeSample {
  Sh1Rgb sh;            // incoming radiance, RGB SH L1
  float shadow = 1.0f;  // static sun visibility in [0, 1] (1 = lit)
  int validProbes = 0;  // corners with weight > 0 that are valid; 0 = the all-invalid rule applied
};

// Trilinear interpolation of the 8 probes around `position` (clamped into the grid's
// box), weights renormalised over the valid probes. When all 8 are invalid, their
// stored payloads are interpolated as they are: the cooker fills an invalid probe with
// its nearest valid probe's values. An empty or inconsistent grid gives black, lit.
ProbeSample sampleProbes(const format::ProbeGrid& grid, const glm::vec3& position);

// The grid whose box (probe positions' bounds) holds `position` — the first one when
// boxes overlap — else the one whose box is nearest; -1 when there are none.
int findProbeGrid(const std::vector<format::ProbeGrid>& grids, const glm::vec3& position);

// sampleProbes on findProbeGrid's grid; black and lit when the level has no probes.
ProbeSample sampleProbes(const std::vector<format::ProbeGrid>& grids, const glm::vec3& position);

}  // namespace glim::math
