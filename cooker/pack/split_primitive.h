// Splits a primitive whose vertex count exceeds what 16-bit indices address
// (GLES2 without OES_element_index_uint) into several that each fit, walking
// the triangles in order and starting a new part when the next triangle would
// bring in one vertex too many. Vertices shared across a cut are duplicated.
#pragma once

#include <cstdint>
#include <vector>

#include "cooker/import/scene.h"

namespace glim::pack {

struct PrimitivePart {
  cook::Primitive primitive;
  std::vector<uint32_t> sourceVertex;  // per part vertex: its index in the input, to carry extra attributes
};

// Parts of at most maxVertices vertices each (maxVertices >= 3); the input
// itself when it already fits. Indices must be in range (packScene checks).
std::vector<PrimitivePart> splitPrimitive(const cook::Primitive& p, uint32_t maxVertices);

}  // namespace glim::pack
