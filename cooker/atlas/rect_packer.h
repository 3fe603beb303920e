// MaxRects bin packing (Jukka Jylänki, "A Thousand Ways to Pack the Bin", 2010),
// best-short-side-fit: keeps a list of maximal free rectangles and places each
// rectangle where it leaves the least leftover on its shorter side. Deterministic:
// ties break on position, then on the free list order.
#pragma once

#include <optional>
#include <vector>

namespace glim::cook {

struct PackedRect {
  int x = 0, y = 0, width = 0, height = 0;
};

class MaxRectsBin {
 public:
  MaxRectsBin(int width, int height);
  // Places a width×height rectangle, or returns nullopt when it does not fit.
  std::optional<PackedRect> insert(int width, int height);
  long long usedArea() const { return used_; }

 private:
  void split(const PackedRect& placed);
  void prune();
  int width_, height_;
  long long used_ = 0;
  std::vector<PackedRect> free_;
};

}  // namespace glim::cook
