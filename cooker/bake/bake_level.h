// The whole lightmap bake as one function: Scene -> format::Level for a target.
//   pack (geometry, materials, ...) -> atlas -> texels (+ back-face validity)
//   -> radiosity passes -> encode -> lightmap pages + instance lightmap transforms.
// Each stage runs only when the scene calls for it; the report says what was
// skipped and why, and how long each stage took.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cooker/bake/bake_hooks.h"
#include "cooker/import/scene.h"
#include "cooker/pack/pack_scene.h"
#include "cooker/plan/bake_plan.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/seams/seam_discontinuity.h"
#include "cooker/shadow/distance_field.h"
#include "cooker/texels/texels.h"
#include "cooker/atlas/atlas.h"
#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::cook {

// Work counters per effect: what the bake did, so that a skipped effect provably did nothing.
struct BakeWork {
  uint64_t atlasInstances = 0;      // instances given a lightmap rectangle
  uint64_t lightmapTexels = 0;      // valid lightmap texels
  uint64_t emissiveRays = 0;        // pass 1's capture rays
  uint64_t bounceRays = 0;          // the rays of every pass after the first
  uint64_t lightSamples = 0;        // analytic lights: (point, light) pairs sampled with a shadow ray
  uint64_t shadowMapTexels = 0;     // the sun's shadow map, texels rendered
  uint64_t distanceFieldTexels = 0; // lightmap texels given a distance-field value
  uint64_t probes = 0;              // probes captured
  uint64_t probeRays = 0;
  uint64_t skinRecords = 0;         // SKIN records packed
  uint64_t environmentTexels = 0;   // prefiltered environment texels (all levels)
};

// The seam stitch (docs/bake.md "Seams"): what it found, what it moved, and the decoded gap
// between the two sides of the seams (gap / range, seam_discontinuity.h) before and after.
// "before" decodes the stitched texels' baked values, encoded in the same luma range.
struct SeamReport {
  bool stitched = false;
  size_t edges = 0, instances = 0, creases = 0;
  size_t pairs = 0, skippedPairs = 0, texels = 0, codeMoves = 0;
  SeamDiscontinuity before, after;
  double maxTexelChange = 0.0;  // the largest change of a stitched texel's decoded irradiance / range
  double seconds = 0.0;
};

struct BakeStage {
  std::string name;
  double seconds = 0.0;     // wall
  double cpuSeconds = 0.0;  // CPU time of the whole process (every thread) during the stage
};

struct BakeReport {
  size_t texels = 0, validTexels = 0, invalidTexels = 0, conservativeTexels = 0;
  int pages = 0, pageSize = 0;
  double occupancy = 0.0;
  int cubeResolution = 0;
  std::string sampler;                // what the lightmap capture used, in words
  uint64_t rays = 0;
  double seconds = 0.0;
  float maxLuma = 0.0f;
  size_t clippedL0 = 0, clippedL1 = 0;
  size_t probes = 0, invalidProbes = 0, movedProbes = 0;
  size_t shadowEdgeTexels = 0;
  SeamReport seams;
  std::vector<PassReport> passes;
  std::vector<BakeStage> stages;
  std::vector<std::string> notes;     // what was skipped and why
  std::vector<std::string> warnings;
  BakePlan plan;                      // what was decided, and why
  BakeWork work;                      // what was done: zero for every effect the plan left out
  bool sharedLighting = false;        // bakeLevels: this target reused another target's bake
};

// What the bake computed before encoding, for analysis (glimcook sweep's error metrics).
struct BakeDetail {
  AtlasLayout atlas;
  TexelSet texels;
  LightmapLighting lighting;   // float accumulated SH per texel, dilated
  std::optional<ShadowDistanceField> distanceField;
  std::vector<format::ProbeGrid> probeGrids;
};

// Plans (cooker/plan), bakes and packs one level for options.pack.target. `detail`, when
// given, receives the unencoded lighting.
Result<format::Level> bakeLevel(const Scene& scene, const BakeOptions& options, BakeReport& report,
                                BakeDetail* detail = nullptr);

// Bakes the lighting once and packs every target of `targets` from it: a target whose
// lightmap page limit gives a different atlas gets a bake of its own (reports[i].notes says
// so). Each level is byte for byte what bakeLevel() makes for that target alone.
// `reports` gets one report per target. `hooks` (bake_hooks.h) may stand between the stages
// and their work; the bytes are the same with or without them.
Result<std::vector<format::Level>> bakeLevels(const Scene& scene, const BakeOptions& options,
                                              const std::vector<format::Target>& targets,
                                              std::vector<BakeReport>& reports, BakeDetail* detail = nullptr,
                                              const BakeHooks* hooks = nullptr);

}  // namespace glim::cook
