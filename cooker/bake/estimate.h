// The cost of a bake plan before anything is baked (glimcook plan): the atlas and the
// texels it makes, the probes it places, the rays of each pass, and the seconds those take
// on this machine at a rays/s measured on a sample of the scene's own texels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cooker/import/scene.h"
#include "cooker/plan/bake_plan.h"
#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::cook {

struct BakeEstimate {
  int pages = 0, pageSize = 0;
  double occupancy = 0.0;
  uint64_t texels = 0;             // valid before the back-face test (which the bake runs; it only removes)
  uint64_t pointsPerPass = 0;      // expected captures per pass (interpolation skips the rest)
  std::vector<uint64_t> raysPerPass;
  int passes = 0;
  uint64_t probes = 0, probeRays = 0;
  double closure = 0.0;            // share of a texel's hemisphere that sees geometry (sampled)
  double bounceRatio = 0.0;        // mean albedo × closure: what a bounce keeps of the previous one
  uint64_t rays = 0;               // all passes and the probes
  // Timing: measured on a sample of texels unless given; not part of the stable JSON.
  double raysPerSecond = 0.0;
  bool measured = false;
  double seconds = 0.0;
  uint64_t sampledPoints = 0;

  // Stable: same plan and scene -> same bytes (no timing).
  std::string json(int indent = 2) const;
  std::string timingJson() const;
  std::vector<std::string> lines() const;
};

// `raysPerSecond` > 0 skips the measurement (a figure from an earlier bake).
Result<BakeEstimate> estimateBake(const Scene& scene, const BakePlan& plan, format::Target target,
                                  double raysPerSecond = 0.0);

}  // namespace glim::cook
