// Raster packing into a strip of fixed width: each shape is a set of texels (row
// runs), and goes to the lowest place — then the leftmost — where its texels stay
// more than `padding` texels (Chebyshev) from every texel placed before, into the
// holes and concavities other shapes leave, not only on top of them (what a
// skyline of column heights can do). Each row of the strip is kept as its sorted
// free intervals (the texels no placed shape's padded footprint covers), so a
// shape's feasible x positions at a height are the intersection, over its rows,
// of the free intervals long enough for each run, shifted by the run's start.
// Deterministic: the same shapes in the same order give the same places.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace glim::cook {

struct RasterShape {
  int width = 0, height = 0;
  // Per row (bottom up), its texels as runs [start, end) in [0, width); a row may be empty.
  std::vector<std::vector<std::pair<int, int>>> rows;
};

class RasterPacker {
 public:
  RasterPacker(int width, int padding);
  struct Place {
    int x = 0, y = 0;
  };
  // The lowest, then leftmost, place for `s`; nullopt when it is wider than the strip, or
  // when its top would end above `maxTop` (a bound from another candidate: stop looking).
  std::optional<Place> find(const RasterShape& s, int maxTop = -1) const;
  // Marks s's texels, grown by the padding, as taken.
  void place(const RasterShape& s, const Place& at);
  int height() const { return height_; }  // top of the highest texel placed
  int usedWidth() const { return usedWidth_; }

 private:
  using Intervals = std::vector<std::pair<int, int>>;  // [start, end), sorted, disjoint
  const Intervals& freeRow(int y) const;
  void take(int y, int start, int end);
  int width_, padding_;
  int height_ = 0, usedWidth_ = 0;
  std::vector<Intervals> free_;   // per row; rows at and above free_.size() are all free
  std::vector<int> longest_;      // per row: its longest free interval
  Intervals all_;                 // a row with nothing in it
};

}  // namespace glim::cook
