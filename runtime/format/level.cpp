#include "runtime/format/level.h"

#include <algorithm>

namespace glim::format {

const char* targetName(Target t) {
  switch (t) {
    case Target::Ios: return "ios";
    case Target::Mac: return "mac";
    case Target::Pc: return "pc";
  }
  return "?";
}

uint32_t streamStride(StreamSlot slot, uint32_t flags) {
  switch (slot) {
    case kStreamPosition: return (flags & kPrimFloatPositions) ? 12 : 8;  // unorm16x4, w = 0 (4-byte aligned)
    case kStreamNormal: return (flags & kPrimHasNormals) ? 4 : 0;
    case kStreamTangent: return (flags & kPrimHasTangents) ? 8 : 0;
    case kStreamUv0: return (flags & kPrimHasUv0) ? ((flags & kPrimFloatUv0) ? 8 : 4) : 0;
    case kStreamUv1: return (flags & kPrimHasUv1) ? ((flags & kPrimFloatUv1) ? 8 : 4) : 0;
    case kStreamCurvature: return (flags & kPrimHasCurvature) ? 1 : 0;
    case kStreamIndex: return (flags & kPrimIndices32) ? 4 : 2;  // per index, not per vertex
    case kStreamCount: break;
  }
  return 0;
}

uint32_t fullMipCount(uint32_t width, uint32_t height) {
  uint32_t n = 1;
  for (uint32_t m = std::max(width, height); m > 1; m >>= 1) ++n;
  return n;
}

uint64_t mipChainBytes(uint32_t width, uint32_t height, uint32_t mipCount) {
  if (width == 0 || height == 0 || width > kMaxTextureSize || height > kMaxTextureSize) return 0;
  if (mipCount == 0 || mipCount > fullMipCount(width, height)) return 0;
  uint64_t total = 0;
  for (uint32_t level = 0; level < mipCount; ++level) {
    total += uint64_t{width} * height * 4u;
    width = std::max(1u, width / 2);
    height = std::max(1u, height / 2);
  }
  return total;
}

}  // namespace glim::format
