// IEEE 754 binary16 ("half") conversion: the runtime uploads halves for
// GL_OES_texture_half_float / GL3 and the format stores probe SH as halves.
#pragma once

#include <cstdint>

namespace glim::math {

// Round-to-nearest-even; overflow gives ±inf, NaN stays NaN, tiny values become subnormals.
uint16_t floatToHalf(float value);
float halfToFloat(uint16_t half);

// Relative error bound of floatToHalf for normal-range values (|x| in [6.1e-5, 65504]):
// half a unit in the last place of an 11-bit significand.
constexpr float kHalfRelativeError = 1.0f / 2048.0f;

}  // namespace glim::math
