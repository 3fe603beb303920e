#include "cooker/pack/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "runtime/math/srgb.h"
#include "runtime/math/unorm.h"

namespace glim::pack {

namespace {

struct Tap {
  uint32_t index;
  float weight;
};

// For each destination texel along one axis, the source texels it covers and
// the fraction of each (interval overlap of [i*s, (i+1)*s), s = src/dst).
std::vector<std::vector<Tap>> axisTaps(uint32_t src, uint32_t dst) {
  std::vector<std::vector<Tap>> taps(dst);
  const double scale = static_cast<double>(src) / dst;
  for (uint32_t i = 0; i < dst; ++i) {
    const double a = i * scale, b = (i + 1) * scale;
    for (auto k = static_cast<uint32_t>(std::floor(a)); k < src && k < b; ++k) {
      const double overlap = std::min(b, k + 1.0) - std::max(a, static_cast<double>(k));
      if (overlap > 0.0) taps[i].push_back({k, static_cast<float>(overlap / scale)});
    }
  }
  return taps;
}

const std::array<float, 256>& srgbTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[static_cast<size_t>(i)] = math::srgbToLinear(static_cast<float>(i) / 255.0f);
    return t;
  }();
  return table;
}

}  // namespace

std::vector<uint8_t> downsampleRgba8(const uint8_t* rgba, uint32_t width, uint32_t height, bool srgb) {
  const uint32_t w = std::max(1u, width / 2), h = std::max(1u, height / 2);
  const auto tx = axisTaps(width, w), ty = axisTaps(height, h);
  const auto& lin = srgbTable();
  std::vector<uint8_t> out(size_t{w} * h * 4);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      float acc[4] = {0, 0, 0, 0};
      for (const Tap& sy : ty[y]) {
        for (const Tap& sx : tx[x]) {
          const uint8_t* p = rgba + (size_t{sy.index} * width + sx.index) * 4;
          const float wgt = sx.weight * sy.weight;
          for (int c = 0; c < 3; ++c) acc[c] += wgt * (srgb ? lin[p[c]] : static_cast<float>(p[c]) / 255.0f);
          acc[3] += wgt * static_cast<float>(p[3]) / 255.0f;
        }
      }
      uint8_t* o = out.data() + (size_t{y} * w + x) * 4;
      for (int c = 0; c < 3; ++c) o[c] = math::encodeUnorm8(srgb ? math::linearToSrgb(acc[c]) : acc[c]);
      o[3] = math::encodeUnorm8(acc[3]);
    }
  }
  return out;
}

MipChain buildMipChain(const uint8_t* rgba, uint32_t width, uint32_t height, bool srgb, uint32_t maxSize) {
  std::vector<std::vector<uint8_t>> levels;
  levels.emplace_back(rgba, rgba + size_t{width} * height * 4);
  std::vector<std::pair<uint32_t, uint32_t>> sizes = {{width, height}};
  while (sizes.back().first > 1 || sizes.back().second > 1) {
    const auto [w, h] = sizes.back();
    levels.push_back(downsampleRgba8(levels.back().data(), w, h, srgb));
    sizes.emplace_back(std::max(1u, w / 2), std::max(1u, h / 2));
  }
  size_t first = 0;
  while (first + 1 < sizes.size() && std::max(sizes[first].first, sizes[first].second) > maxSize) ++first;
  MipChain chain;
  chain.width = sizes[first].first;
  chain.height = sizes[first].second;
  chain.mipCount = static_cast<uint32_t>(sizes.size() - first);
  for (size_t i = first; i < levels.size(); ++i) chain.rgba.insert(chain.rgba.end(), levels[i].begin(), levels[i].end());
  return chain;
}

}  // namespace glim::pack
