// Writes images for --dump and reports through OpenImageIO, atomically (temp file
// + rename). EXR gets float channels, PNG 8-bit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "platform/result.h"

namespace glim::cook {

// Float pixels (row-major, `channels` per pixel) to EXR; names label the channels (optional).
Status writeExr(const std::string& path, int width, int height, int channels, const std::vector<float>& pixels,
                const std::vector<std::string>& channelNames = {});

// 8-bit pixels (row-major, `channels` per pixel: 1, 3 or 4) to PNG.
Status writePng(const std::string& path, int width, int height, int channels, const std::vector<uint8_t>& pixels);

}  // namespace glim::cook
