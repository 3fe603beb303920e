// Baked probes -> the level's format::ProbeGrid (16-byte payloads, runtime/math/probe_codec.h).
// Invalid probes keep their invalid flag but carry the values of their nearest valid
// probe, so the run-time lookup has a defined, constant-time answer where all 8
// corners of a cell are invalid (docs/probes.md "All corners invalid").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cooker/probes/bake_probes.h"
#include "runtime/format/level.h"

namespace glim::cook {

struct ProbeEncodeStats {
  size_t clipped = 0;    // luma above the half range (65504), scaled down
  size_t nonFinite = 0;  // NaN/Inf SH stored as black
  size_t filled = 0;     // invalid probes given their nearest valid probe's values
  // A line for the bake's warnings when something was clipped or broken; "" otherwise.
  std::string warning() const;
};

format::ProbeGrid makeProbeGrid(const BakedProbeGrid& grid, ProbeEncodeStats* stats = nullptr);
std::vector<format::ProbeGrid> makeProbeGrids(const ProbeBake& bake, ProbeEncodeStats* stats = nullptr);

// For each probe, the index of the valid probe whose values it carries: itself when
// valid, else the nearest valid one in 6-connected grid steps (ties: the lowest index
// reached first); -1 for all when the grid has no valid probe.
std::vector<long> nearestValidProbe(const ProbeGridLayout& layout, const std::vector<uint8_t>& valid);

}  // namespace glim::cook
