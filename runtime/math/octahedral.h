// Octahedral unit-vector encoding (Cigolle et al., JCGT 2014, "A Survey of
// Efficient Representations for Independent Unit Vectors"): a direction folds
// onto the octahedron, then onto the square [-1,1]^2, stored as two snorm16.
// Two shorts per normal instead of three floats; the angular error is bounded
// by kOctSnorm16MaxErrorRadians (tested in tests/format).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace glim::math {

// Worst-case angle between a unit vector and decodeOctSnorm16(encodeOctSnorm16(v)).
// The survey measures 0.0035 degrees (6e-5 rad) for 2 x 16-bit "precise" oct;
// we promise 1e-4 rad, checked over 200k directions in tests/format.
constexpr float kOctSnorm16MaxErrorRadians = 1.0e-4f;

glm::vec2 octEncode(const glm::vec3& unitVector);   // -> [-1,1]^2
glm::vec3 octDecode(const glm::vec2& octCoords);    // -> unit vector

struct OctSnorm16 {
  int16_t x = 0;
  int16_t y = 0;
};

// Encodes with the rounding of the 4 neighbouring grid points that decodes
// closest to the input ("precise" variant of the survey), so the bound holds.
OctSnorm16 encodeOctSnorm16(const glm::vec3& unitVector);
glm::vec3 decodeOctSnorm16(OctSnorm16 q);

}  // namespace glim::math
