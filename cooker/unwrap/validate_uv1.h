// Checks of authored lightmap UVs (TEXCOORD_1) before they are baked into
// (docs/bake.md "Unwrap"): values outside [0, 1], and triangles that cover the
// same lightmap texels — TEXCOORD_1 copied from a TEXCOORD_0 with mirrored or
// tiled shells. Overlap is measured by rasterising every triangle's UV over the
// mesh's UV bounds on a grid (pixel centres, top-left rule, so triangles that
// only share an edge never count twice) and counting pixels covered twice.
#pragma once

#include <cstddef>

#include "cooker/import/scene.h"

namespace glim::cook {

struct Uv1Check {
  bool present = false;         // every primitive has uv1
  size_t outsideUnitSquare = 0; // vertices with a coordinate outside [0, 1]
  size_t coveredPixels = 0;     // grid pixels covered at least once
  size_t overlappingPixels = 0; // grid pixels covered more than once
  int gridSize = 0;
  double overlapShare() const { return coveredPixels ? double(overlappingPixels) / double(coveredPixels) : 0.0; }
  // More than 1 % of the covered lightmap is shared by two triangles.
  bool overlapping() const { return overlapShare() > 0.01; }
};

// gridSize 0: from the triangle count (64 … 1024).
Uv1Check checkUv1(const Mesh& mesh, int gridSize = 0);

}  // namespace glim::cook
