// Chart segmentation by region growing (docs/bake.md "Unwrap"): from a seed, a
// chart takes the neighbouring triangles whose normal lies within a cone about
// the chart's area-weighted mean normal, cheapest first, the cost being the
// normal's deviation plus a seam term (the share of the triangle's perimeter
// that would become chart boundary). Deterministic: seeds in triangle order,
// ties broken by triangle index.
#pragma once

#include <cstdint>
#include <vector>

#include "cooker/unwrap/mesh_topology.h"

namespace glim::cook::unwrap {

struct SegmentOptions {
  double maxConeAngle = 1.0471975511965976;  // radians: normal deviation from the chart's axis
  double seamWeight = 0.15;                  // weight of the seam term against (1 - cos deviation)
};

// Per triangle its chart, 0 … chartCount-1; zero-area triangles get -1.
std::vector<int32_t> segmentCharts(const WeldedMesh& mesh, const SegmentOptions& options, int& chartCount);

// Re-segments the triangles of one chart (ascending indices, all of chart[t] == old)
// with `options`: the first new chart keeps the id `old`, the others get chartCount,
// chartCount + 1, …
void resegmentChart(const WeldedMesh& mesh, const SegmentOptions& options, const std::vector<uint32_t>& triangles,
                    std::vector<int32_t>& chart, int& chartCount);

}  // namespace glim::cook::unwrap
