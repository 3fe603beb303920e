#include "cooker/atlas/atlas.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "cooker/atlas/rect_packer.h"

namespace glim::cook {

namespace {

struct Chart {
  int instance = -1;
  double worldArea = 0.0;
  double uvArea = 0.0;
  double objectArea = 0.0;
  glm::dvec2 uvMin{0.0}, uvMax{0.0};
  int width = 0, height = 0;  // inner, texels
  float density = 0.0f;
};

Chart measure(const Scene& scene, int instanceIndex) {
  Chart c;
  c.instance = instanceIndex;
  const Instance& inst = scene.instances[size_t(instanceIndex)];
  const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
  glm::dmat4 m(inst.transform);
  bool first = true;
  for (const Primitive& p : mesh.primitives) {
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      uint32_t i0 = p.indices[t], i1 = p.indices[t + 1], i2 = p.indices[t + 2];
      glm::dvec3 a(m * glm::dvec4(glm::dvec3(p.positions[i0]), 1.0));
      glm::dvec3 b(m * glm::dvec4(glm::dvec3(p.positions[i1]), 1.0));
      glm::dvec3 d(m * glm::dvec4(glm::dvec3(p.positions[i2]), 1.0));
      c.worldArea += 0.5 * glm::length(glm::cross(b - a, d - a));
      const glm::dvec3 o0(p.positions[i0]), o1(p.positions[i1]), o2(p.positions[i2]);
      c.objectArea += 0.5 * glm::length(glm::cross(o1 - o0, o2 - o0));
      glm::dvec2 u0(p.uv1[i0]), u1(p.uv1[i1]), u2(p.uv1[i2]);
      glm::dvec2 e1 = u1 - u0, e2 = u2 - u0;
      c.uvArea += 0.5 * std::fabs(e1.x * e2.y - e1.y * e2.x);
      for (const glm::dvec2& u : {u0, u1, u2}) {
        if (first) { c.uvMin = c.uvMax = u; first = false; }
        c.uvMin = glm::min(c.uvMin, u);
        c.uvMax = glm::max(c.uvMax, u);
      }
    }
  }
  return c;
}

std::string instanceName(const Scene& scene, int i) {
  const std::string& n = scene.instances[size_t(i)].name;
  return "instance " + std::to_string(i) + (n.empty() ? "" : " (" + n + ")");
}

// Packs all rectangles into as few pages of `size` as needed; placement per rectangle.
struct Placement {
  int page = 0;
  PackedRect rect;
};
std::vector<Placement> packPages(const std::vector<PackedRect>& outer, const std::vector<size_t>& order, int size,
                                 int maxPages, int& pagesUsed) {
  std::vector<MaxRectsBin> bins;
  std::vector<Placement> placed(outer.size());
  for (size_t k : order) {
    bool done = false;
    for (size_t b = 0; b < bins.size() && !done; ++b) {
      if (auto r = bins[b].insert(outer[k].width, outer[k].height)) {
        placed[k] = {int(b), *r};
        done = true;
      }
    }
    if (!done) {
      if (int(bins.size()) >= maxPages) {
        pagesUsed = -1;
        return {};
      }
      bins.emplace_back(size, size);
      auto r = bins.back().insert(outer[k].width, outer[k].height);
      if (!r) {
        pagesUsed = -1;
        return {};
      }
      placed[k] = {int(bins.size() - 1), *r};
    }
  }
  pagesUsed = int(bins.size());
  return placed;
}

}  // namespace

Result<AtlasLayout> packAtlas(const Scene& scene, const AtlasOptions& options) {
  if (!(options.texelsPerMeter > 0.0f) || !std::isfinite(options.texelsPerMeter) || options.texelsPerMeter > 1e4f)
    return makeError("atlas: texelsPerMeter must be in (0, 10000], got " + std::to_string(options.texelsPerMeter));
  if (options.maxPageSize < 16 || options.maxPageSize > 16384)
    return makeError("atlas: maxPageSize must be in [16, 16384], got " + std::to_string(options.maxPageSize));
  if (options.padding < 0 || options.padding > 64)
    return makeError("atlas: padding must be in [0, 64], got " + std::to_string(options.padding));

  AtlasLayout layout;
  layout.entryOfInstance.assign(scene.instances.size(), -1);
  const int pad = (options.padding + 1) / 2;  // per side: neighbours' contents are 2·pad apart
  const int maxInner = options.maxPageSize - 2 * pad;
  const int minSide = std::clamp(options.minRectSize, 1, maxInner);

  std::vector<Chart> charts;
  std::vector<int> rectOf;  // per chart: its rectangle (instances of a shared layout share one)
  struct Shared {
    int group;
    double ratio;
    int rect, width, height;
  };
  std::vector<Shared> shared;
  int rects = 0;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (!inst.lightmapped || inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    Chart c = measure(scene, int(i));
    if (!(c.uvArea > 1e-12) || !(c.worldArea > 1e-12)) {
      layout.warnings.push_back(instanceName(scene, int(i)) + ": lightmap UVs or surface have no area; lit by probes instead");
      continue;
    }
    const float density = inst.texelsPerMeter ? *inst.texelsPerMeter : options.texelsPerMeter;
    double k = density * std::sqrt(c.worldArea / c.uvArea);  // texels per UV unit
    glm::dvec2 extent = (c.uvMax - c.uvMin) * k;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    double ratio = 0.0;  // generated UVs: this instance's density over the layout's
    if (mesh.lightmapGrid && mesh.lightmapGrid->texelsPerUnit > 0.0f && c.objectArea > 0.0) {
      // Generated UVs: the layout's [0, 1]² scaled by this instance's density against the
      // layout's, exactly width × height texels where they agree (docs/bake.md "Unwrap").
      const LightmapGrid& g = *mesh.lightmapGrid;
      const double r = density * std::sqrt(c.worldArea / c.objectArea) / double(g.texelsPerUnit);
      c.uvMin = glm::dvec2(0.0);
      c.uvMax = glm::dvec2(1.0);
      extent = glm::dvec2(g.width, g.height) * r;
      ratio = r;
      if (std::fabs(r - 1.0) < 1e-4) {
        extent = glm::dvec2(g.width, g.height);
        ratio = 1.0;
      }
    }
    double shrink = 1.0;
    if (std::max(extent.x, extent.y) > maxInner) {
      shrink = maxInner / std::max(extent.x, extent.y);
      layout.warnings.push_back(instanceName(scene, int(i)) + ": too large for a " +
                                std::to_string(options.maxPageSize) + " page at " +
                                std::to_string(density) + " texels/m; density reduced to " +
                                std::to_string(density * shrink));
    }
    c.width = std::clamp(int(std::ceil(extent.x * shrink - 1e-9)), minSide, maxInner);
    c.height = std::clamp(int(std::ceil(extent.y * shrink - 1e-9)), minSide, maxInner);
    c.density = float(density * shrink);
    // A layout several meshes share (one lightmapped instance each) is one rectangle for
    // every member scaled by the same ratio (all of them, unless a node sets its own density).
    int rect = -1;
    if (ratio > 0.0 && mesh.lightmapGrid->group >= 0) {
      const int group = mesh.lightmapGrid->group;
      const double r = ratio * shrink;
      for (const Shared& sh : shared)
        if (sh.group == group && std::fabs(sh.ratio - r) < 1e-4 * r) {
          rect = sh.rect;
          c.width = sh.width;
          c.height = sh.height;
        }
      if (rect < 0) {
        rect = rects++;
        shared.push_back({group, r, rect, c.width, c.height});
      }
    } else {
      rect = rects++;
    }
    rectOf.push_back(rect);
    charts.push_back(c);
  }
  if (charts.empty()) return layout;

  std::vector<PackedRect> outer(static_cast<size_t>(rects));
  std::vector<int> firstChart(static_cast<size_t>(rects), -1);
  long long totalArea = 0;
  int longest = 0;
  for (size_t k = 0; k < charts.size(); ++k) {
    const int r = rectOf[k];
    if (firstChart[size_t(r)] >= 0) continue;
    firstChart[size_t(r)] = int(k);
    outer[size_t(r)] = {0, 0, charts[k].width + 2 * pad, charts[k].height + 2 * pad};
    totalArea += static_cast<long long>(outer[size_t(r)].width) * outer[size_t(r)].height;
    longest = std::max({longest, outer[size_t(r)].width, outer[size_t(r)].height});
  }
  // Tallest first, then widest, then instance order: a deterministic MaxRects order.
  std::vector<size_t> order(outer.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (outer[a].height != outer[b].height) return outer[a].height > outer[b].height;
    return outer[a].width > outer[b].width;
  });

  // One page sized to the content: the smallest side, a multiple of 4 (at least 16), that
  // holds every rectangle — doubling steps up from the area's square root, then bisection;
  // else as many full-size pages as needed.
  std::vector<Placement> placed;
  int pages = -1, size = options.maxPageSize;
  {
    auto roundUp = [&](double v) { return std::min(options.maxPageSize, std::max(16, 4 * int(std::ceil(v / 4.0 - 1e-9)))); };
    const int lower = roundUp(std::max(std::sqrt(double(totalArea)), double(longest)));
    std::vector<int> sizes;
    for (int v = lower; v < options.maxPageSize; v += 4) sizes.push_back(v);
    sizes.push_back(options.maxPageSize);
    auto fits = [&](size_t k, std::vector<Placement>& out) {
      int used = -1;
      out = packPages(outer, order, sizes[k], 1, used);
      return used == 1;
    };
    // Doubling steps to the first size that fits, then bisection below it.
    std::vector<Placement> trial;
    size_t lo = 0, hi = sizes.size();  // sizes[hi] fits (hi == size() : none known)
    for (size_t step = 1, k = 0; k < sizes.size(); k = std::min(sizes.size() - 1, k + step), step *= 2) {
      if (fits(k, trial)) {
        hi = k;
        placed = std::move(trial);
        break;
      }
      lo = k + 1;
      if (k == sizes.size() - 1) break;
    }
    if (hi < sizes.size()) {
      while (lo < hi) {
        const size_t mid = (lo + hi) / 2;
        if (fits(mid, trial)) {
          hi = mid;
          placed = std::move(trial);
        } else {
          lo = mid + 1;
        }
      }
      size = sizes[hi];
      pages = 1;
      // The placement of sizes[hi] itself (bisection may have left a larger one's).
      if (!fits(hi, placed)) return makeError("atlas: internal error: a page of " + std::to_string(size) + " stopped fitting");
    }
  }
  if (pages != 1) {
    size = options.maxPageSize;
    placed = packPages(outer, order, size, 4096, pages);
    if (pages < 0) return makeError("atlas: could not pack " + std::to_string(charts.size()) + " instances into pages");
  }

  layout.pageSize = size;
  layout.pageCount = pages;
  long long inner = 0;
  for (size_t k = 0; k < charts.size(); ++k) {
    const Chart& c = charts[k];
    const Placement& pl = placed[size_t(rectOf[k])];
    AtlasEntry e;
    e.instance = c.instance;
    e.page = pl.page;
    e.x = pl.rect.x + pad;
    e.y = pl.rect.y + pad;
    e.width = c.width;
    e.height = c.height;
    e.texelsPerMeter = c.density;
    glm::dvec2 uvExtent = glm::max(c.uvMax - c.uvMin, glm::dvec2(1e-12));
    glm::dvec2 scale = glm::dvec2(e.width, e.height) / (double(size) * uvExtent);
    e.scale = glm::vec2(scale);
    e.offset = glm::vec2(glm::dvec2(e.x, e.y) / double(size) - c.uvMin * scale);
    layout.entryOfInstance[size_t(c.instance)] = int(layout.entries.size());
    layout.entries.push_back(e);
    if (firstChart[size_t(rectOf[k])] == int(k)) inner += static_cast<long long>(e.width) * e.height;
  }
  layout.occupancy = double(inner) / (double(pages) * double(size) * double(size));
  return layout;
}

}  // namespace glim::cook
