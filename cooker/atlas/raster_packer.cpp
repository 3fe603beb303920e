#include "cooker/atlas/raster_packer.h"

#include <algorithm>
#include <climits>

namespace glim::cook {

RasterPacker::RasterPacker(int width, int padding) : width_(width), padding_(padding) { all_.push_back({0, width}); }

const RasterPacker::Intervals& RasterPacker::freeRow(int y) const {
  return y < int(free_.size()) ? free_[size_t(y)] : all_;
}

std::optional<RasterPacker::Place> RasterPacker::find(const RasterShape& s, int maxTop) const {
  if (s.width <= 0 || s.width > width_) return std::nullopt;
  // Rows by their widest run first: the row most likely not to fit rejects a height soonest.
  std::vector<int> order;
  std::vector<int> widest(size_t(s.height), 0);
  for (int r = 0; r < s.height; ++r) {
    for (const auto& run : s.rows[size_t(r)]) widest[size_t(r)] = std::max(widest[size_t(r)], run.second - run.first);
    if (widest[size_t(r)] > 0) order.push_back(r);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return widest[size_t(a)] > widest[size_t(b)]; });
  if (order.empty()) return Place{0, 0};
  const int first = order.front();
  Intervals feasible, next;
  // Every height up to the top of what is placed, then the first free one above it.
  const int rows = int(longest_.size());
  for (int y = 0;; ++y) {
    if (maxTop >= 0 && y + s.height > maxTop) return std::nullopt;
    if (y >= int(free_.size())) return Place{0, y};  // everything from here up is free
    // Cheap rejection first: a row whose longest free interval is shorter than the shape's
    // widest run there.
    bool possible = true;
    for (int r : order) {
      if (y + r >= rows) break;
      if (longest_[size_t(y + r)] < widest[size_t(r)]) {
        possible = false;
        break;
      }
    }
    if (!possible) continue;
    (void)first;
    // x such that the whole shape fits: start from [0, width - shape width].
    feasible.assign(1, {0, width_ - s.width + 1});
    for (int r : order) {
      const Intervals& row = freeRow(y + r);
      for (const auto& run : s.rows[size_t(r)]) {
        const int len = run.second - run.first;
        // x where [x + start, x + end) lies in one free interval: [f.start - start, f.end - end].
        next.clear();
        size_t i = 0;
        // Only the free intervals that can meet [feasible.front, feasible.back) matter.
        const int lowX = feasible.front().first, highX = feasible.back().second;
        auto from = std::lower_bound(row.begin(), row.end(), lowX + run.second,
                                     [](const std::pair<int, int>& f, int v) { return f.second < v; });
        for (auto it = from; it != row.end(); ++it) {
          const auto& f = *it;
          if (f.first - run.first >= highX) break;
          if (f.second - f.first < len) continue;
          const int lo = f.first - run.first, hi = f.second - run.second + 1;  // [lo, hi)
          while (i < feasible.size() && feasible[i].second <= lo) ++i;
          for (size_t j = i; j < feasible.size() && feasible[j].first < hi; ++j) {
            const int a = std::max(lo, feasible[j].first), b = std::min(hi, feasible[j].second);
            if (a < b) next.push_back({a, b});
          }
        }
        feasible.swap(next);
        if (feasible.empty()) break;
      }
      if (feasible.empty()) break;
    }
    if (!feasible.empty()) return Place{feasible.front().first, y};
  }
}

void RasterPacker::take(int y, int start, int end) {
  start = std::max(start, 0);
  end = std::min(end, width_);
  if (start >= end || y < 0) return;
  while (int(free_.size()) <= y) {
    free_.push_back(all_);
    longest_.push_back(width_);
  }
  Intervals& row = free_[size_t(y)];
  Intervals out;
  out.reserve(row.size() + 1);
  for (const auto& f : row) {
    if (f.second <= start || f.first >= end) {
      out.push_back(f);
      continue;
    }
    if (f.first < start) out.push_back({f.first, start});
    if (f.second > end) out.push_back({end, f.second});
  }
  row.swap(out);
  int longest = 0;
  for (const auto& f : row) longest = std::max(longest, f.second - f.first);
  longest_[size_t(y)] = longest;
}

void RasterPacker::place(const RasterShape& s, const Place& at) {
  // The footprint grown by the padding: each run widened by it, over the rows within it.
  for (int r = 0; r < s.height; ++r)
    for (const auto& run : s.rows[size_t(r)]) {
      for (int dy = -padding_; dy <= padding_; ++dy)
        take(at.y + r + dy, at.x + run.first - padding_, at.x + run.second + padding_);
      height_ = std::max(height_, at.y + r + 1);
      usedWidth_ = std::max(usedWidth_, at.x + run.second);
    }
}

}  // namespace glim::cook
