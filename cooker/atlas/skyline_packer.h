// Skyline bottom-left packing into a strip of fixed width: keeps the top edge
// of what is placed as a list of segments and puts each rectangle where its top
// ends lowest (ties: leftmost). O(segments) per rectangle, so it takes the many
// small charts of an unwrapped mesh (cooker/unwrap), where MaxRects' pruning is
// quadratic in its free list. Deterministic: the same sizes in the same order
// give the same places.
#pragma once

#include <vector>

#include "cooker/atlas/rect_packer.h"

namespace glim::cook {

class SkylinePacker {
 public:
  explicit SkylinePacker(int width);
  // Places a width×height rectangle; nullopt only when it is wider than the strip.
  std::optional<PackedRect> insert(int width, int height);
  int height() const { return height_; }  // the highest top so far

 private:
  struct Segment {
    int x, y, width;
  };
  int width_, height_ = 0;
  std::vector<Segment> skyline_;
};

}  // namespace glim::cook
