// cook::Primitive (float streams) -> format::Primitive (GPU streams): positions
// unorm16 in the primitive's bounds or float when that step would exceed the
// error bound, normals/tangents octahedral snorm16, UVs unorm16 in their range or
// float, indices 16-bit when the vertex count allows. docs/format.md has the rules.
#pragma once

#include <cstdint>
#include <vector>

#include "cooker/import/scene.h"
#include "runtime/format/level.h"

namespace glim::pack {

struct QuantiseOptions {
  float positionErrorBound = 0.0005f;  // metres: worst error a unorm16 position may have
  float uv0ErrorBound = 1.0f / (8.0f * 2048.0f);   // UV units (1/8 texel of the largest texture)
  float uv1ErrorBound = 1.0f / (8.0f * 1024.0f);   // 1/8 texel of the largest lightmap page
  bool allowIndices32 = true;
};

// The primitive must have at least one triangle, in-range indices, and (when
// !allowIndices32) at most kMaxVertices16 vertices; streams whose length differs
// from the position count are left out. `curvature` (skin parameter c in [0,1]
// per vertex) may be empty.
format::Primitive quantisePrimitive(const cook::Primitive& p, uint32_t material, const QuantiseOptions& opts,
                                    const std::vector<float>& curvature = {});

// Float positions back from a quantised primitive (for tests and tools).
std::vector<float> decodePositions(const format::Primitive& p);  // xyz per vertex

}  // namespace glim::pack
