#include "cooker/atlas/rect_packer.h"

#include <algorithm>
#include <climits>

namespace glim::cook {

namespace {
bool contains(const PackedRect& a, const PackedRect& b) {
  return b.x >= a.x && b.y >= a.y && b.x + b.width <= a.x + a.width && b.y + b.height <= a.y + a.height;
}
bool overlaps(const PackedRect& a, const PackedRect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}
}  // namespace

MaxRectsBin::MaxRectsBin(int width, int height) : width_(width), height_(height) {
  free_.push_back({0, 0, width, height});
}

std::optional<PackedRect> MaxRectsBin::insert(int width, int height) {
  if (width <= 0 || height <= 0 || width > width_ || height > height_) return std::nullopt;
  std::optional<PackedRect> best;
  int bestShort = INT_MAX, bestLong = INT_MAX;
  for (const PackedRect& f : free_) {
    if (f.width < width || f.height < height) continue;
    int leftoverW = f.width - width, leftoverH = f.height - height;
    int shortSide = std::min(leftoverW, leftoverH), longSide = std::max(leftoverW, leftoverH);
    bool better = shortSide < bestShort || (shortSide == bestShort && longSide < bestLong) ||
                  (shortSide == bestShort && longSide == bestLong && best &&
                   (f.y < best->y || (f.y == best->y && f.x < best->x)));
    if (!best || better) {
      best = PackedRect{f.x, f.y, width, height};
      bestShort = shortSide;
      bestLong = longSide;
    }
  }
  if (!best) return std::nullopt;
  split(*best);
  prune();
  used_ += static_cast<long long>(width) * height;
  return best;
}

void MaxRectsBin::split(const PackedRect& p) {
  std::vector<PackedRect> next;
  next.reserve(free_.size() + 4);
  for (const PackedRect& f : free_) {
    if (!overlaps(f, p)) {
      next.push_back(f);
      continue;
    }
    if (p.x > f.x) next.push_back({f.x, f.y, p.x - f.x, f.height});
    if (p.x + p.width < f.x + f.width) next.push_back({p.x + p.width, f.y, f.x + f.width - (p.x + p.width), f.height});
    if (p.y > f.y) next.push_back({f.x, f.y, f.width, p.y - f.y});
    if (p.y + p.height < f.y + f.height) next.push_back({f.x, p.y + p.height, f.width, f.y + f.height - (p.y + p.height)});
  }
  free_ = std::move(next);
}

void MaxRectsBin::prune() {
  // Drop free rectangles contained in another (keep the first of identical ones).
  std::vector<bool> dead(free_.size(), false);
  for (size_t i = 0; i < free_.size(); ++i) {
    if (dead[i]) continue;
    for (size_t j = 0; j < free_.size(); ++j) {
      if (i == j || dead[j]) continue;
      if (contains(free_[j], free_[i]) && !(contains(free_[i], free_[j]) && i < j)) {
        dead[i] = true;
        break;
      }
    }
  }
  std::vector<PackedRect> kept;
  for (size_t i = 0; i < free_.size(); ++i)
    if (!dead[i]) kept.push_back(free_[i]);
  free_ = std::move(kept);
}

}  // namespace glim::cook
