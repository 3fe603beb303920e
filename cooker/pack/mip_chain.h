// Mip chains for RGBA8 textures: each level is an area-weighted box filter of
// the previous one (exact for even sizes, fractional weights for odd ones),
// computed in linear space for sRGB images (decode, average, re-encode) so
// distant surfaces keep their brightness; alpha is averaged as stored.
#pragma once

#include <cstdint>
#include <vector>

namespace glim::pack {

struct MipChain {
  uint32_t width = 0;   // of level 0
  uint32_t height = 0;
  uint32_t mipCount = 0;
  std::vector<uint8_t> rgba;  // levels back to back, level 0 first
};

// One level down: max(1, w/2) x max(1, h/2).
std::vector<uint8_t> downsampleRgba8(const uint8_t* rgba, uint32_t width, uint32_t height, bool srgb);

// Full chain down to 1x1, then leading levels dropped until level 0 fits maxSize.
MipChain buildMipChain(const uint8_t* rgba, uint32_t width, uint32_t height, bool srgb, uint32_t maxSize);

}  // namespace glim::pack
