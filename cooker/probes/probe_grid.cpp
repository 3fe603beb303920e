#include "cooker/probes/probe_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <glm/gtx/component_wise.hpp>

namespace glim::cook {

namespace {

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string vec(const glm::vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%g, %g, %g)", double(v.x), double(v.y), double(v.z));
  return b;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glm::ivec3 countsFor(const glm::vec3& extent, float spacing) {
  glm::ivec3 c;
  // Above 2^20 per axis the cap widens the spacing anyway; the clamp keeps the int in range.
  for (int a = 0; a < 3; ++a) c[a] = int(std::min(std::floor(extent[a] / spacing), 1048576.0f)) + 1;
  return c;
}

size_t product(const glm::ivec3& c) { return size_t(c.x) * size_t(c.y) * size_t(c.z); }

}  // namespace

Bounds probeLitBounds(const Scene& scene, bool everythingProbeLit) {
  Bounds b;
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) continue;
    if (inst.lightmapped && !inst.dynamic && !everythingProbeLit) continue;
    for (const Primitive& p : scene.meshes[size_t(inst.mesh)].primitives)
      for (const glm::vec3& v : p.positions) b.extend(glm::vec3(inst.transform * glm::vec4(v, 1.0f)));
  }
  return b;
}

ProbeGridLayout layoutProbeGrid(const glm::vec3& min, const glm::vec3& max, float spacing, size_t maxProbes,
                                bool* widened) {
  const glm::vec3 extent = glm::max(max - min, glm::vec3(0.0f));
  maxProbes = std::max<size_t>(maxProbes, 1);
  glm::ivec3 counts = countsFor(extent, spacing);
  bool wide = false;
  auto tooMany = [&] { return product(counts) > maxProbes || glm::any(glm::greaterThan(counts, glm::ivec3(kMaxProbesPerAxis))); };
  while (tooMany()) {
    // Jump by the cube root of the excess (exact for a cube), at least 1 %: flat boxes need more.
    const double excess = std::max(double(product(counts)) / double(maxProbes),
                                   double(glm::compMax(counts)) / double(kMaxProbesPerAxis));
    spacing *= std::max(1.01f, float(std::cbrt(excess)));
    counts = countsFor(extent, spacing);
    wide = true;
  }
  if (widened) *widened = wide;
  ProbeGridLayout g;
  g.spacing = glm::vec3(spacing);
  g.counts = counts;
  // Centred: the lattice's leftover (extent mod spacing) is split between both ends.
  g.origin = (min + max) * 0.5f - glm::vec3(counts - 1) * spacing * 0.5f;
  return g;
}

float autoProbeSpacing(const Bounds& b, size_t budget, float minSpacing) {
  const glm::dvec3 e = glm::max(glm::dvec3(b.max) - glm::dvec3(b.min), glm::dvec3(0.0));
  budget = std::max<size_t>(budget, 1);
  auto probes = [&](double s) {
    double n = 1.0;
    for (int a = 0; a < 3; ++a) n *= std::floor(e[a] / s) + 2.0;
    return n;
  };
  double lo = std::max(1e-3, double(minSpacing));
  if (probes(lo) <= double(budget)) return float(lo);
  double hi = lo;
  while (probes(hi) > double(budget)) hi *= 2.0;  // 2^3 probes (one cell) fit any budget >= 8
  for (int i = 0; i < 60; ++i) {  // bisection: the count only falls as s grows
    const double mid = 0.5 * (lo + hi);
    (probes(mid) <= double(budget) ? hi : lo) = mid;
  }
  // Rounded up to 3 significant digits (a spacing a person can read), then to a float that
  // is still within the budget.
  const double step = std::pow(10.0, std::floor(std::log10(hi)) - 2.0);
  float s = float(std::ceil(hi / step) * step);
  if (probes(double(s)) > double(budget)) s = float(hi);
  while (probes(double(s)) > double(budget)) s = std::nextafter(s, INFINITY);
  return s;
}

Result<ProbePlacement> placeProbeGrids(const Scene& scene, const ProbePlacementOptions& options) {
  const std::string name = sceneName(scene);
  if (!(options.defaultSpacing >= 0.0f) || !std::isfinite(options.defaultSpacing))
    return makeError(name + ": probe spacing must be a positive number of metres (or 0: from the content), got " +
                     num(options.defaultSpacing));
  if (options.maxProbesPerGrid < 1) return makeError(name + ": probe cap per grid must be at least 1");

  ProbePlacement out;
  auto add = [&](const glm::vec3& lo, const glm::vec3& hi, float spacing, const std::string& what) {
    bool widened = false;
    ProbeGridLayout g = layoutProbeGrid(lo, hi, spacing, options.maxProbesPerGrid, &widened);
    if (widened)
      out.warnings.push_back(name + ": " + what + ": spacing " + num(spacing) + " m would need more than " +
                             std::to_string(options.maxProbesPerGrid) + " probes; widened to " + num(g.spacing.x) +
                             " m");
    out.notes.push_back("probes: " + what + ": " + std::to_string(g.counts.x) + "x" + std::to_string(g.counts.y) +
                        "x" + std::to_string(g.counts.z) + " probes, spacing " + num(g.spacing.x) + " m, from " +
                        vec(g.origin));
    out.grids.push_back(g);
  };

  if (!scene.probeVolumes.empty()) {
    for (size_t i = 0; i < scene.probeVolumes.size(); ++i) {
      const ProbeVolume& v = scene.probeVolumes[i];
      const std::string what = "probe volume " + std::to_string(i);
      if (!finite(v.min) || !finite(v.max) || glm::any(glm::greaterThan(v.min, v.max)))
        return makeError(name + ": " + what + ": min " + vec(v.min) + " and max " + vec(v.max) +
                         " are not a finite box with min <= max");
      if (!(v.spacing > 0.0f) || !std::isfinite(v.spacing))
        return makeError(name + ": " + what + ": spacing must be a positive number of metres, got " + num(v.spacing));
      add(v.min, v.max, options.spacingOverride > 0.0f ? options.spacingOverride : v.spacing, what);
    }
    return out;
  }

  Bounds b = probeLitBounds(scene, options.everythingProbeLit);
  std::string what = "default volume around probe-lit content";
  if (b.empty && options.wholeSceneVolume) {
    b = probeLitBounds(scene, true);
    what = "default volume around the whole scene (forced on)";
  }
  if (b.empty) {
    out.notes.push_back("probes: skipped, no probe volume given and no dynamic or probe-lit static content");
    return out;
  }
  if (!finite(b.min) || !finite(b.max))
    return makeError(name + ": probe-lit content has non-finite vertex positions; cannot place probes");
  float spacing = options.spacingOverride > 0.0f ? options.spacingOverride : options.defaultSpacing;
  if (!(spacing > 0.0f)) {
    spacing = autoProbeSpacing(b, options.probeBudget, options.minAutoSpacing);
    what += " (spacing from its size, at most " + std::to_string(options.probeBudget) + " probes)";
  }
  const glm::vec3 margin(spacing * 0.5f);
  add(b.min - margin, b.max + margin, spacing, what);
  return out;
}

}  // namespace glim::cook
