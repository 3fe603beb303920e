#include "samples/make_sample/chart_layout.h"

#include <algorithm>

namespace glim::sample {
namespace {

struct Item {
  double w = 0.0;  // as placed (after the optional rotation)
  double h = 0.0;
  size_t index = 0;
};

struct Packing {
  std::vector<glm::dvec2> positions;  // metres, lower-left corner of each placed chart
  double side = 0.0;
};

// Next-fit shelves in a strip of the given width; items arrive tallest first.
Packing packShelves(const std::vector<Item>& items, double stripWidth, double gutter) {
  Packing packing;
  packing.positions.resize(items.size());
  const double margin = 0.5 * gutter;
  double x = margin, y = margin, shelfHeight = 0.0, usedWidth = 0.0;
  for (const Item& item : items) {
    if (x > margin && x + item.w + margin > stripWidth) {
      y += shelfHeight + gutter;
      x = margin;
      shelfHeight = 0.0;
    }
    packing.positions[item.index] = {x, y};
    usedWidth = std::max(usedWidth, x + item.w);
    x += item.w + gutter;
    shelfHeight = std::max(shelfHeight, item.h);
  }
  packing.side = std::max(usedWidth, y + shelfHeight) + margin;
  return packing;
}

}  // namespace

ChartLayout layoutCharts(const std::vector<ChartSize>& charts, double gutterMetres) {
  ChartLayout layout;
  if (charts.empty()) return layout;

  // Long side horizontal: shelves waste less height that way.
  std::vector<Item> order;
  order.reserve(charts.size());
  double widest = 0.0, totalWidth = 0.0;
  for (size_t i = 0; i < charts.size(); ++i) {
    const bool rotate = charts[i].height > charts[i].width;
    Item item{rotate ? charts[i].height : charts[i].width,
              rotate ? charts[i].width : charts[i].height, i};
    widest = std::max(widest, item.w);
    totalWidth += item.w + gutterMetres;
    order.push_back(item);
  }
  std::stable_sort(order.begin(), order.end(), [](const Item& a, const Item& b) {
    if (a.h != b.h) return a.h > b.h;
    return a.w > b.w;
  });

  const double minStrip = widest + gutterMetres;
  const double maxStrip = totalWidth;  // every chart on one shelf
  constexpr int kCandidates = 64;
  Packing best;
  for (int c = 0; c <= kCandidates; ++c) {
    const double strip = minStrip + (maxStrip - minStrip) * c / kCandidates;
    Packing packing = packShelves(order, strip, gutterMetres);
    if (c == 0 || packing.side < best.side) best = std::move(packing);
  }

  layout.sideMetres = best.side;
  const double scale = 1.0 / best.side;
  layout.charts.resize(charts.size());
  for (size_t i = 0; i < charts.size(); ++i) {
    ChartPlacement& placement = layout.charts[i];
    placement.origin = best.positions[i] * scale;
    placement.scale = scale;
    placement.rotated = charts[i].height > charts[i].width;
    placement.width = charts[i].width;
    placement.height = charts[i].height;
  }
  return layout;
}

glm::vec2 chartPointToUV(const ChartPlacement& chart, double s, double t) {
  // A rotated chart is turned a quarter turn (not mirrored), so every chart
  // keeps the same UV winding as its triangles.
  const glm::dvec2 local = chart.rotated ? glm::dvec2(chart.height - t, s) : glm::dvec2(s, t);
  return glm::vec2(chart.origin + local * chart.scale);
}

}  // namespace glim::sample
