#include "runtime/math/probe_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/math/probe_codec.h"

namespace glim::math {

namespace {

// Below this total weight of valid corners (the position sits on an invalid probe),
// the valid corners share equally rather than dividing by almost nothing.
constexpr float kMinValidWeight = 1e-6f;

bool consistent(const format::ProbeGrid& g) {
  uint64_t n = 1;
  for (uint32_t c : g.counts) n *= c;
  return n > 0 && g.probes.size() == n;
}

struct Axis {
  uint32_t lo = 0, hi = 0;
  float t = 0.0f;  // weight of hi
};

Axis locate(float p, float origin, float spacing, uint32_t count) {
  Axis a;
  if (count <= 1) return a;
  float u = (p - origin) / spacing;
  if (!std::isfinite(u)) u = p > origin ? float(count - 1) : 0.0f;  // NaN position: the lower end
  u = std::clamp(u, 0.0f, float(count - 1));
  a.lo = std::min(uint32_t(u), count - 2);
  a.hi = a.lo + 1;
  a.t = std::clamp(u - float(a.lo), 0.0f, 1.0f);
  return a;
}

}  // namespace

ProbeSample sampleProbes(const format::ProbeGrid& grid, const glm::vec3& position) {
  ProbeSample out;
  if (!consistent(grid)) return out;
  Axis ax[3];
  for (int a = 0; a < 3; ++a) ax[a] = locate(position[a], grid.origin[size_t(a)], grid.spacing[size_t(a)], grid.counts[size_t(a)]);

  DecodedProbe corner[8];
  float weight[8];
  float validWeight = 0.0f;
  int validCount = 0;
  for (int k = 0; k < 8; ++k) {
    const uint32_t x = (k & 1) ? ax[0].hi : ax[0].lo;
    const uint32_t y = (k & 2) ? ax[1].hi : ax[1].lo;
    const uint32_t z = (k & 4) ? ax[2].hi : ax[2].lo;
    const float wx = (k & 1) ? ax[0].t : 1.0f - ax[0].t;
    const float wy = (k & 2) ? ax[1].t : 1.0f - ax[1].t;
    const float wz = (k & 4) ? ax[2].t : 1.0f - ax[2].t;
    const size_t index = size_t(x) + size_t(grid.counts[0]) * (size_t(y) + size_t(grid.counts[1]) * size_t(z));
    corner[k] = decodeProbe(grid.probes[index]);
    weight[k] = wx * wy * wz;
    if (corner[k].valid) {
      validWeight += weight[k];
      ++validCount;
    }
  }

  if (validCount > 0) {
    for (int k = 0; k < 8; ++k) {
      if (!corner[k].valid) weight[k] = 0.0f;
      else weight[k] = validWeight > kMinValidWeight ? weight[k] / validWeight : 1.0f / float(validCount);
    }
  }
  // else: all 8 invalid — keep the plain trilinear weights over the cooker's filled values.

  out.shadow = 0.0f;
  for (int k = 0; k < 8; ++k) {
    if (weight[k] == 0.0f) continue;
    const Sh1Rgb rgb = probeRgb(corner[k]);
    for (int i = 0; i < 4; ++i) out.sh.c[size_t(i)] += weight[k] * rgb.c[size_t(i)];
    out.shadow += weight[k] * corner[k].shadow;
    if (corner[k].valid) ++out.validProbes;
  }
  out.shadow = std::clamp(out.shadow, 0.0f, 1.0f);
  return out;
}

int findProbeGrid(const std::vector<format::ProbeGrid>& grids, const glm::vec3& position) {
  int best = -1;
  float bestDistance = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < grids.size(); ++i) {
    const format::ProbeGrid& g = grids[i];
    if (!consistent(g)) continue;
    float d2 = 0.0f;
    for (int a = 0; a < 3; ++a) {
      const float lo = g.origin[size_t(a)];
      const float hi = lo + float(g.counts[size_t(a)] - 1) * g.spacing[size_t(a)];
      const float outside = std::max({lo - position[a], position[a] - hi, 0.0f});
      d2 += outside * outside;
    }
    if (d2 == 0.0f) return int(i);
    if (d2 < bestDistance) {
      bestDistance = d2;
      best = int(i);
    }
  }
  return best;
}

ProbeSample sampleProbes(const std::vector<format::ProbeGrid>& grids, const glm::vec3& position) {
  const int g = findProbeGrid(grids, position);
  return g < 0 ? ProbeSample{} : sampleProbes(grids[size_t(g)], position);
}

}  // namespace glim::math
