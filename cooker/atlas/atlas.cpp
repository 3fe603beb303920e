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

int nextPowerOfTwo(int v) {
  int p = 1;
  while (p < v) p <<= 1;
  return p;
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
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    if (!inst.lightmapped || inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    Chart c = measure(scene, int(i));
    if (!(c.uvArea > 1e-12) || !(c.worldArea > 1e-12)) {
      layout.warnings.push_back(instanceName(scene, int(i)) + ": lightmap UVs or surface have no area; lit by probes instead");
      continue;
    }
    double k = options.texelsPerMeter * std::sqrt(c.worldArea / c.uvArea);  // texels per UV unit
    glm::dvec2 extent = (c.uvMax - c.uvMin) * k;
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    if (mesh.lightmapGrid && mesh.lightmapGrid->texelsPerUnit > 0.0f && c.objectArea > 0.0) {
      // Generated UVs: the layout's [0, 1]² scaled by this instance's density against the
      // layout's, exactly width × height texels where they agree (docs/bake.md "Unwrap").
      const LightmapGrid& g = *mesh.lightmapGrid;
      const double r = options.texelsPerMeter * std::sqrt(c.worldArea / c.objectArea) / double(g.texelsPerUnit);
      c.uvMin = glm::dvec2(0.0);
      c.uvMax = glm::dvec2(1.0);
      extent = glm::dvec2(g.width, g.height) * r;
      if (std::fabs(r - 1.0) < 1e-4) extent = glm::dvec2(g.width, g.height);
    }
    double shrink = 1.0;
    if (std::max(extent.x, extent.y) > maxInner) {
      shrink = maxInner / std::max(extent.x, extent.y);
      layout.warnings.push_back(instanceName(scene, int(i)) + ": too large for a " +
                                std::to_string(options.maxPageSize) + " page at " +
                                std::to_string(options.texelsPerMeter) + " texels/m; density reduced to " +
                                std::to_string(options.texelsPerMeter * shrink));
    }
    c.width = std::clamp(int(std::ceil(extent.x * shrink - 1e-9)), minSide, maxInner);
    c.height = std::clamp(int(std::ceil(extent.y * shrink - 1e-9)), minSide, maxInner);
    c.density = float(options.texelsPerMeter * shrink);
    charts.push_back(c);
  }

  std::vector<PackedRect> outer;
  long long totalArea = 0;
  for (const Chart& c : charts) {
    outer.push_back({0, 0, c.width + 2 * pad, c.height + 2 * pad});
    totalArea += static_cast<long long>(outer.back().width) * outer.back().height;
  }
  // Tallest first, then widest, then instance order: a deterministic MaxRects order.
  std::vector<size_t> order(outer.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (outer[a].height != outer[b].height) return outer[a].height > outer[b].height;
    return outer[a].width > outer[b].width;
  });

  if (charts.empty()) return layout;

  // The smallest power-of-two page that holds everything; else as many full-size pages as needed.
  int size = std::min(options.maxPageSize, std::max(16, nextPowerOfTwo(int(std::ceil(std::sqrt(double(totalArea)))))));
  std::vector<Placement> placed;
  int pages = -1;
  for (; size < options.maxPageSize; size *= 2) {
    placed = packPages(outer, order, size, 1, pages);
    if (pages == 1) break;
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
    AtlasEntry e;
    e.instance = c.instance;
    e.page = placed[k].page;
    e.x = placed[k].rect.x + pad;
    e.y = placed[k].rect.y + pad;
    e.width = c.width;
    e.height = c.height;
    e.texelsPerMeter = c.density;
    glm::dvec2 uvExtent = glm::max(c.uvMax - c.uvMin, glm::dvec2(1e-12));
    glm::dvec2 scale = glm::dvec2(e.width, e.height) / (double(size) * uvExtent);
    e.scale = glm::vec2(scale);
    e.offset = glm::vec2(glm::dvec2(e.x, e.y) / double(size) - c.uvMin * scale);
    layout.entryOfInstance[size_t(c.instance)] = int(layout.entries.size());
    layout.entries.push_back(e);
    inner += static_cast<long long>(e.width) * e.height;
  }
  layout.occupancy = double(inner) / (double(pages) * double(size) * double(size));
  return layout;
}

}  // namespace glim::cook
