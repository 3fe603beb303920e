// Accumulated SH per texel -> the two RGBA8 lightmap images per page
// (docs/lightmap-encoding.md). The luma range is chosen from the data.
#pragma once

#include <cstdint>
#include <vector>

#include "cooker/encode/luma_range.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/texels/texels.h"

namespace glim::cook {

struct EncodedLightmapPage {
  int size = 0;
  std::vector<uint8_t> image0;  // RGBA8 (L0, L1x/L0, L1y/L0, L1z/L0)
  std::vector<uint8_t> image1;  // RGBA8 (chroma r, chroma g, DF shadow, reserved)
};

struct EncodedLightmap {
  float maxLuma = 1.0f;
  std::vector<EncodedLightmapPage> pages;
  size_t clippedL0 = 0;
  size_t clippedL1 = 0;
  size_t encodedTexels = 0;
};

// The luma range encodeLightmap chooses for `lighting` (luma_range.h, over the valid texels).
float lightmapLumaRange(const LightmapLighting& lighting, const TexelSet& texels, const LumaRangeOptions& range = {});

// `shadowDf` ([page][texel], may be empty = fully lit, 255) fills the spare channel.
EncodedLightmap encodeLightmap(const LightmapLighting& lighting, const TexelSet& texels,
                               const std::vector<std::vector<uint8_t>>& shadowDf = {},
                               const LumaRangeOptions& range = {});

}  // namespace glim::cook
