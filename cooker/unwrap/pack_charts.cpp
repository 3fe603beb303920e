#include "cooker/unwrap/pack_charts.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <numeric>
#include <tuple>

#include "cooker/atlas/raster_packer.h"
#include "cooker/atlas/skyline_packer.h"

namespace glim::cook::unwrap {

namespace {

double cross(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; counter-clockwise, no repeated points.
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(), [](const glm::dvec2& a, const glm::dvec2& b) { return std::tie(a.x, a.y) < std::tie(b.x, b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<glm::dvec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

glm::dvec2 rotate(const glm::dvec2& u, double c, double s) { return {c * u.x - s * u.y, s * u.x + c * u.y}; }

void boxOf(const std::vector<glm::dvec2>& pts, double a, glm::dvec2& lo, glm::dvec2& hi) {
  const double c = std::cos(a), s = std::sin(a);
  lo = glm::dvec2(1e300);
  hi = glm::dvec2(-1e300);
  for (const glm::dvec2& p : pts) {
    const glm::dvec2 r = rotate(p, c, s);
    lo = glm::min(lo, r);
    hi = glm::max(hi, r);
  }
}

// The rotation with the smallest bounding box (one edge of the minimum-area rectangle
// lies along a hull edge), turned so that the box is at least as tall as wide.
double bestAngle(const std::vector<glm::dvec2>& hull) {
  double best = -1.0, angle = 0.0;
  const size_t n = hull.size();
  for (size_t e = 0; e < (n < 3 ? size_t(1) : n); ++e) {
    double a = 0.0;
    if (n >= 3) {
      const glm::dvec2 d = hull[(e + 1) % n] - hull[e];
      a = -std::atan2(d.y, d.x);
    }
    glm::dvec2 lo, hi;
    boxOf(hull, a, lo, hi);
    const double area = (hi.x - lo.x) * (hi.y - lo.y);
    if ((hi.x - lo.x) > (hi.y - lo.y)) a += 1.5707963267948966;
    if (best < 0.0 || area < best * (1.0 - 1e-12)) {
      best = area;
      angle = a;
    }
  }
  return angle;
}

// Whether texel [x, x+1]×[y, y+1] and the triangle overlap (separating axes).
bool touches(int x, int y, const glm::dvec2 t[3], double orientation) {
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 a = t[k], b = t[(k + 1) % 3];
    glm::dvec2 n(b.y - a.y, a.x - b.x);  // outward for a counter-clockwise triangle
    if (orientation < 0) n = -n;
    double minProj = 1e300;
    for (int c = 0; c < 4; ++c) minProj = std::min(minProj, glm::dot(glm::dvec2(x + (c & 1), y + (c >> 1)) - a, n));
    if (minProj >= 0.0) return false;
  }
  return true;
}

// A chart at one rotation: its conservative raster.
struct Footprint {
  double angle = 0.0;
  glm::dvec2 origin{0.0};          // rotated UV × density at texel position (0.5, 0.5)
  int width = 0, height = 0;
  std::vector<int> bottom, top;    // per column: lowest touched row, highest + 1 (INT_MAX / INT_MIN: empty)
  size_t texels = 0;
  RasterShape shape;               // the same texels as row runs (cooker/atlas/raster_packer.h)
};

Footprint rasterise(const ChartShape& chart, double angle, double density) {
  Footprint f;
  f.angle = angle;
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<glm::dvec2> q(chart.uv.size());
  glm::dvec2 lo(1e300), hi(-1e300);
  for (size_t i = 0; i < q.size(); ++i) {
    q[i] = rotate(chart.uv[i], c, s) * density;
    lo = glm::min(lo, q[i]);
    hi = glm::max(hi, q[i]);
  }
  f.origin = lo;
  for (glm::dvec2& p : q) p = p - lo + glm::dvec2(0.5);
  f.width = int(std::ceil(hi.x - lo.x + 0.5)) + 1;
  f.height = int(std::ceil(hi.y - lo.y + 0.5)) + 1;
  std::vector<uint8_t> raster(size_t(f.width) * size_t(f.height), 0);
  if (chart.triangles.empty()) {
    raster[0] = 1;
  } else {
    for (size_t t = 0; t + 2 < chart.triangles.size(); t += 3) {
      const glm::dvec2 v[3] = {q[chart.triangles[t]], q[chart.triangles[t + 1]], q[chart.triangles[t + 2]]};
      const double orientation = cross(v[0], v[1], v[2]);
      const glm::dvec2 bl = glm::min(v[0], glm::min(v[1], v[2])), bh = glm::max(v[0], glm::max(v[1], v[2]));
      const int x1 = std::min(f.width - 1, int(std::floor(bh.x))), y1 = std::min(f.height - 1, int(std::floor(bh.y)));
      for (int y = std::max(0, int(std::floor(bl.y))); y <= y1; ++y)
        for (int x = std::max(0, int(std::floor(bl.x))); x <= x1; ++x) {
          uint8_t& r = raster[size_t(y) * size_t(f.width) + size_t(x)];
          if (!r && (x + 1 > bl.x && x < bh.x && y + 1 > bl.y && y < bh.y) && touches(x, y, v, orientation)) r = 1;
        }
    }
  }
  f.bottom.assign(size_t(f.width), INT_MAX);
  f.top.assign(size_t(f.width), INT_MIN);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x)
      if (raster[size_t(y) * size_t(f.width) + size_t(x)]) {
        ++f.texels;
        f.bottom[size_t(x)] = std::min(f.bottom[size_t(x)], y);
        f.top[size_t(x)] = std::max(f.top[size_t(x)], y + 1);
      }
  // Row runs, for the raster packer.
  f.shape.rows.assign(size_t(f.height), {});
  for (int y = 0; y < f.height; ++y) {
    const uint8_t* row = &raster[size_t(y) * size_t(f.width)];
    for (int x = 0; x < f.width;) {
      if (!row[x]) {
        ++x;
        continue;
      }
      int e = x;
      while (e < f.width && row[e]) ++e;
      f.shape.rows[size_t(y)].push_back({x, e});
      x = e;
    }
  }
  // Trim empty columns and rows at the far ends (the raster was sized with a spare texel).
  while (f.width > 1 && f.top[size_t(f.width - 1)] == INT_MIN) {
    --f.width;
    f.bottom.pop_back();
    f.top.pop_back();
  }
  int maxTop = 1;
  for (int t : f.top) maxTop = std::max(maxTop, t);
  f.height = maxTop;
  f.shape.rows.resize(size_t(f.height));
  f.shape.width = f.width;
  f.shape.height = f.height;
  return f;
}

ChartPlacement placement(const Footprint& f, int x, int y) {
  ChartPlacement p;
  p.angle = f.angle;
  p.origin = f.origin;
  p.offset = glm::dvec2(x + 0.5, y + 0.5);
  p.x = x;
  p.y = y;
  p.width = f.width;
  p.height = f.height;
  p.texels = f.texels;
  return p;
}

ChartLayout packRectangles(const std::vector<ChartShape>& charts, double density, int padding) {
  ChartLayout layout;
  layout.profiles = false;
  layout.charts.resize(charts.size());
  long long outerArea = 0;
  int widest = 1;
  for (size_t c = 0; c < charts.size(); ++c) {
    ChartPlacement& p = layout.charts[c];
    if (!charts[c].triangles.empty()) p.angle = bestAngle(convexHull(charts[c].uv));
    glm::dvec2 lo, hi;
    boxOf(charts[c].uv, p.angle, lo, hi);
    const glm::dvec2 size = (hi - lo) * density;
    p.width = int(std::ceil(size.x + 1.0));  // holds the chart with half a texel to spare on each side
    p.height = int(std::ceil(size.y + 1.0));
    p.origin = lo * density;
    p.offset = (glm::dvec2(p.width, p.height) - size) * 0.5;
    p.texels = size_t(p.width) * size_t(p.height);
    outerArea += static_cast<long long>(p.width + padding) * (p.height + padding);
    widest = std::max(widest, p.width + padding);
  }
  std::vector<size_t> order(charts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const ChartPlacement &x = layout.charts[a], &y = layout.charts[b];
    return x.height != y.height ? x.height > y.height : x.width > y.width;
  });
  SkylinePacker packer(std::max(widest, int(std::ceil(std::sqrt(double(outerArea))))));
  for (size_t c : order) {
    ChartPlacement& p = layout.charts[c];
    auto r = packer.insert(p.width + padding, p.height + padding);  // never wider than the strip
    p.x = r->x;
    p.y = r->y;
    p.offset += glm::dvec2(p.x, p.y);
    layout.width = std::max(layout.width, p.x + p.width);
    layout.height = std::max(layout.height, p.y + p.height);
  }
  return layout;
}

// Every chart, largest first, at the lowest place (then leftmost) of its four quarter turns
// where its top ends lowest, into a strip: the raster packer puts charts into each other's
// holes and concavities. Strip widths are tried around the square root of the area the
// charts need; the layout of least area is kept (of the shortest longer side for `square`).
ChartLayout packRaster(const std::vector<ChartShape>& charts, double density, int padding, bool square, int attempts) {
  ChartLayout layout;
  std::vector<std::array<Footprint, 4>> turns(charts.size());
  double need = 0.0;
  int widest = 1;
  for (size_t c = 0; c < charts.size(); ++c) {
    const double a = charts[c].triangles.empty() ? 0.0 : bestAngle(convexHull(charts[c].uv));
    for (int k = 0; k < 4; ++k) turns[c][size_t(k)] = rasterise(charts[c], a + k * 1.5707963267948966, density);
    const Footprint& f = turns[c][0];
    // The chart's texels and half the padding around them: what it takes of a tight layout.
    need += double(f.texels) + 0.5 * padding * 2.0 * double(f.width + f.height) + padding * padding;
    widest = std::max(widest, std::min(turns[c][0].width, turns[c][1].width));
  }
  std::vector<size_t> order(charts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const Footprint &x = turns[a][0], &y = turns[b][0];
    const long long ax = static_cast<long long>(x.width) * x.height, ay = static_cast<long long>(y.width) * y.height;
    return ax != ay ? ax > ay : x.height > y.height;
  });
  auto pack = [&](int w, std::vector<ChartPlacement>& placed, int& usedW, int& usedH) {
    RasterPacker packer(w, padding);
    placed.assign(charts.size(), {});
    for (size_t c : order) {
      size_t pick = 0;
      RasterPacker::Place best;
      int bestTop = INT_MAX;
      for (size_t k = 0; k < 4; ++k) {
        const Footprint& f = turns[c][k];
        const auto at = packer.find(f.shape, bestTop == INT_MAX ? -1 : bestTop);
        if (!at) continue;
        const int top = at->y + f.height;
        if (top < bestTop || (top == bestTop && (at->y < best.y || (at->y == best.y && at->x < best.x)))) {
          bestTop = top;
          best = *at;
          pick = k;
        }
      }
      const Footprint& f = turns[c][pick];
      packer.place(f.shape, best);
      placed[c] = placement(f, best.x, best.y);
    }
    usedW = packer.usedWidth();
    usedH = packer.height();
  };
  auto cost = [&](int w, int h) {
    return square ? static_cast<long long>(std::max(w, h)) * std::max(w, h) : static_cast<long long>(w) * h;
  };
  long long bestCost = -1;
  int w = std::max(widest, int(std::ceil(std::sqrt(need))));
  for (int attempt = 0; attempt < attempts; ++attempt) {
    std::vector<ChartPlacement> placed;
    int usedW = 0, usedH = 0;
    pack(w, placed, usedW, usedH);
    if (bestCost < 0 || cost(usedW, usedH) < bestCost) {
      bestCost = cost(usedW, usedH);
      layout.charts = std::move(placed);
      layout.width = usedW;
      layout.height = usedH;
    }
    // Towards a square: the geometric mean of the strip and the height it gave.
    const int next = std::max(widest, int(std::ceil(std::sqrt(double(w) * double(std::max(usedH, 1))))));
    if (next == w) break;
    w = next;
  }
  return layout;
}

}  // namespace

glm::dvec2 placeUv(const ChartPlacement& p, double texelsPerUnit, const glm::dvec2& u) {
  return p.offset + rotate(u, std::cos(p.angle), std::sin(p.angle)) * texelsPerUnit - p.origin;
}

ChartLayout packCharts(const std::vector<ChartShape>& charts, double texelsPerUnit, int padding, bool square, int attempts) {
  ChartLayout layout = charts.size() > kProfileChartLimit ? packRectangles(charts, texelsPerUnit, padding)
                                                          : packRaster(charts, texelsPerUnit, padding, square, std::max(1, attempts));
  layout.texelsPerUnit = texelsPerUnit;
  layout.width = std::max(layout.width, 1);
  layout.height = std::max(layout.height, 1);
  long long rects = 0, texels = 0;
  for (const ChartPlacement& p : layout.charts) {
    rects += static_cast<long long>(p.width) * p.height;
    texels += static_cast<long long>(p.texels);
  }
  const double all = double(layout.width) * double(layout.height);
  layout.rectOccupancy = double(rects) / all;
  layout.texelOccupancy = double(texels) / all;
  return layout;
}

}  // namespace glim::cook::unwrap
