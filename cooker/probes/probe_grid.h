// Where the irradiance-volume probes go (docs/probes.md "Placement"): a regular
// lattice per box — the scene's extras.glim.probes boxes, or by default one box
// around the content the probes light (static meshes without lightmap UVs and
// dynamic objects), grown by half a spacing on every side.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct ProbeGridLayout {
  glm::vec3 origin{0.0f};   // position of probe (0, 0, 0)
  glm::vec3 spacing{2.0f};  // metres between neighbours, per axis (> 0)
  glm::ivec3 counts{1};     // probes per axis (>= 1)

  size_t probeCount() const { return size_t(counts.x) * size_t(counts.y) * size_t(counts.z); }
  // Probe `index` in x-fastest order, as format::ProbeGrid stores them.
  glm::ivec3 cell(size_t index) const {
    return {int(index % size_t(counts.x)), int(index / size_t(counts.x) % size_t(counts.y)),
            int(index / (size_t(counts.x) * size_t(counts.y)))};
  }
  glm::vec3 position(size_t index) const { return origin + glm::vec3(cell(index)) * spacing; }
};

// The level format's limit per axis (docs/format.md, PROB records).
constexpr int kMaxProbesPerAxis = 65536;

struct ProbePlacementOptions {
  // Metres, for the default box (scene boxes carry their own); 0 = the smallest spacing, at
  // least minAutoSpacing, whose lattice over the content has at most probeBudget probes.
  float defaultSpacing = 2.0f;
  size_t probeBudget = 4096;
  float minAutoSpacing = 0.25f;
  size_t maxProbesPerGrid = 64 * 64 * 64;    // beyond it the spacing widens (warned)
  // The bake plan's forced cases: every static instance counts as probe-lit (the lightmap is
  // left out), and with nothing probe-lit the default volume spans the whole scene.
  bool everythingProbeLit = false;
  float spacingOverride = 0.0f;              // > 0: every grid's spacing (--probe-spacing), given volumes too
  bool wholeSceneVolume = false;
};

struct ProbePlacement {
  std::vector<ProbeGridLayout> grids;
  std::vector<std::string> notes;     // where the grids came from, or why there are none
  std::vector<std::string> warnings;  // spacings widened to respect the cap
};

// World bounds of the static instances without a lightmap and of the dynamic instances.
Bounds probeLitBounds(const Scene& scene, bool everythingProbeLit = false);

// The lattice over [min, max]: floor(extent/spacing) + 1 probes per axis, centred in
// the box; spacing widened (uniformly) until the count is at most maxProbes and no
// axis has more than kMaxProbesPerAxis.
ProbeGridLayout layoutProbeGrid(const glm::vec3& min, const glm::vec3& max, float spacing, size_t maxProbes,
                                bool* widened = nullptr);

// The default volume's spacing from the content's bounds: the smallest s >= minSpacing whose
// lattice over the bounds grown by s/2 on every side (floor(extent/s) + 2 probes per axis)
// has at most `budget` probes.
float autoProbeSpacing(const Bounds& content, size_t budget, float minSpacing);

// Errors name the scene file and the probe volume (non-finite box, spacing <= 0).
Result<ProbePlacement> placeProbeGrids(const Scene& scene, const ProbePlacementOptions& options);

}  // namespace glim::cook
