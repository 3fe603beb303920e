// Differences between two frames of one size (RGBA8, rows top-down), for the
// comparison samples: how many pixels differ by more than a threshold in some
// colour channel, and a grey picture of the difference, amplified so small
// differences show.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace glim::samples {

// Largest |a - b| over R, G and B of pixel i (alpha is ignored).
inline int channelDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t i) {
  int d = 0;
  for (size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[i * 4 + c]) - int(b[i * 4 + c])));
  return d;
}

struct PixelDiffCount {
  size_t over = 0;   // pixels whose largest channel difference exceeds the threshold
  size_t total = 0;  // pixels compared
  double percent() const { return total ? 100.0 * double(over) / double(total) : 0.0; }
};

// Pixels of a and b (same size) whose largest channel difference is more than `threshold`.
inline PixelDiffCount countDifferingPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                                           int threshold) {
  PixelDiffCount n;
  n.total = std::min(a.size(), b.size()) / 4;
  for (size_t i = 0; i < n.total; ++i) n.over += channelDifference(a, b, i) > threshold ? 1 : 0;
  return n;
}

// Grey RGBA8 image: the largest channel difference of each pixel times `gain`, clamped to 255.
inline std::vector<uint8_t> amplifiedDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                                                int gain) {
  const size_t pixels = std::min(a.size(), b.size()) / 4;
  std::vector<uint8_t> out(pixels * 4, 255);
  for (size_t i = 0; i < pixels; ++i) {
    const uint8_t v = uint8_t(std::min(255, channelDifference(a, b, i) * gain));
    out[i * 4] = out[i * 4 + 1] = out[i * 4 + 2] = v;
  }
  return out;
}

}  // namespace glim::samples
