#include "cooker/atlas/skyline_packer.h"

#include <algorithm>
#include <climits>

namespace glim::cook {

SkylinePacker::SkylinePacker(int width) : width_(width) { skyline_.push_back({0, 0, width}); }

std::optional<PackedRect> SkylinePacker::insert(int width, int height) {
  if (width <= 0 || height <= 0 || width > width_) return std::nullopt;
  size_t best = skyline_.size();
  int bestTop = INT_MAX, bestX = INT_MAX, bestY = 0;
  for (size_t i = 0; i < skyline_.size(); ++i) {
    const int x = skyline_[i].x;
    if (x + width > width_) break;
    int y = 0;
    for (size_t j = i; j < skyline_.size() && skyline_[j].x < x + width; ++j) {
      y = std::max(y, skyline_[j].y);
      if (y + height >= bestTop) break;  // cannot beat the best any more
    }
    if (y + height < bestTop || (y + height == bestTop && x < bestX)) {
      best = i;
      bestTop = y + height;
      bestX = x;
      bestY = y;
    }
  }
  if (best == skyline_.size()) return std::nullopt;
  const PackedRect placed{bestX, bestY, width, height};
  // Replace the covered part of the skyline by the rectangle's top.
  std::vector<Segment> next;
  next.reserve(skyline_.size() + 2);
  const int right = bestX + width;
  for (const Segment& s : skyline_) {
    if (s.x + s.width <= bestX) next.push_back(s);
    else if (s.x < bestX) next.push_back({s.x, s.y, bestX - s.x});
  }
  next.push_back({bestX, bestTop, width});
  for (const Segment& s : skyline_) {
    if (s.x >= right) next.push_back(s);
    else if (s.x + s.width > right) next.push_back({right, s.y, s.x + s.width - right});
  }
  // Merge neighbours of equal height.
  skyline_.clear();
  for (const Segment& s : next) {
    if (!skyline_.empty() && skyline_.back().y == s.y && skyline_.back().x + skyline_.back().width == s.x)
      skyline_.back().width += s.width;
    else
      skyline_.push_back(s);
  }
  height_ = std::max(height_, bestTop);
  return placed;
}

}  // namespace glim::cook
