#include "cooker/probes/bake_probes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "cooker/radiosity/radiosity.h"

namespace glim::cook {

namespace {

constexpr double kFourPi = 12.566370614359172;

std::string sceneName(const Scene& scene) {
  return scene.sourcePath.empty() ? "scene" : std::filesystem::path(scene.sourcePath).filename().string();
}

bool doubleSided(const Scene& scene, const SurfaceHit& hit) {
  const Instance& inst = scene.instances[size_t(hit.instance)];
  const Primitive& prim = scene.meshes[size_t(inst.mesh)].primitives[size_t(hit.primitive)];
  return prim.material >= 0 && scene.materials[size_t(prim.material)].doubleSided;
}

}  // namespace

std::vector<float> traceSunVisibility(const Scene& scene, const RadianceCapture& capture,
                                      const std::vector<glm::vec3>& positions, float offset, int threads) {
  const PunctualLight* sun = scene.sun();
  std::vector<float> out(positions.size(), 1.0f);
  if (!sun || positions.empty()) return out;
  const float len = glm::length(sun->direction);
  if (!(len > 0.0f) || !std::isfinite(len)) return out;
  const glm::vec3 toSun = -sun->direction / len;
  std::vector<ShadowRay> rays(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) rays[i] = {positions[i] + toSun * offset, toSun, 1e30f};
  const std::vector<uint8_t> blocked = capture.occluded(rays, threads);
  for (size_t i = 0; i < positions.size(); ++i) out[i] = blocked[i] ? 0.0f : 1.0f;
  return out;
}

Result<ProbeBake> bakeProbes(const Scene& scene, const RadianceCapture& capture, const RadianceFn& finalRadiance,
                             const SunVisibilityFn& sunVisibility, const ProbeBakeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string name = sceneName(scene);
  if (options.cubeResolution < 1 || options.cubeResolution > 512)
    return makeError(name + ": probe cube resolution must be in [1, 512], got " + std::to_string(options.cubeResolution));
  if (options.validityCubeResolution < 1 || options.validityCubeResolution > 512)
    return makeError(name + ": probe validity cube resolution must be in [1, 512], got " +
                     std::to_string(options.validityCubeResolution));
  if (!(options.maxBackFaceShare >= 0.0f && options.maxBackFaceShare <= 1.0f))
    return makeError(name + ": probe back-face share must be in [0, 1]");
  if (options.threads < 0) return makeError(name + ": probe bake threads must be >= 0");
  if (!(options.maxPushOut >= 0.0f && options.maxPushOut <= 4.0f))
    return makeError(name + ": probe push-out must be in [0, 4] spacings");
  if (!finalRadiance) return makeError(name + ": probe bake needs the final radiance of the lightmap bake");

  auto placement = placeProbeGrids(scene, options.placement);
  if (!placement) return placement.error();
  ProbeBake bake;
  bake.notes = placement->notes;
  bake.warnings = placement->warnings;

  // One capture over every grid's probes: the backend parallelises over points.
  std::vector<CapturePoint> points;
  for (const ProbeGridLayout& g : placement->grids)
    for (size_t i = 0; i < g.probeCount(); ++i) points.push_back({g.position(i), glm::vec3(0.0f, 1.0f, 0.0f), true});
  bake.probes = points.size();
  if (points.empty()) return bake;

  CaptureOptions co;
  co.jitter = options.jitter;
  co.seed = options.seed;
  co.threads = options.threads;
  co.normalOffset = options.normalOffset > 0.0f ? options.normalOffset : defaultNormalOffset(scene);

  // Validity: the solid-angle share of back faces of single-sided surfaces. A double-sided
  // surface (foliage, a sheet) has no inside, and emitters are not geometry.
  co.cubeResolution = options.validityCubeResolution;
  RadianceFn backFaces = [&scene](const SurfaceHit& hit, const glm::vec3&) {
    const bool inside = hit.kind == SurfaceHit::Kind::Mesh && hit.backFace && !doubleSided(scene, hit);
    return glm::vec3(inside ? 1.0f : 0.0f);
  };
  CaptureResult validity = capture.capture(points, backFaces, co);
  auto shareOf = [](const CaptureResult& r, size_t i) {
    return std::clamp(float(double(r.sh[i].c[0].x) / (kFourPi * math::kShY0)), 0.0f, 1.0f);
  };
  std::vector<float> share(points.size());
  for (size_t i = 0; i < points.size(); ++i) share[i] = shareOf(validity, i);

  // Push-out: an invalid probe tries the 26 directions to its lattice neighbours at 0.3, 0.6
  // and 0.9 of the push-out reach (a step never lands on a face that lies on the lattice's
  // half-spacing margin), nearest first, and moves to the first place that sees few enough
  // back faces. Probes inside a solid wall or under a floor get the light of the room beside
  // them instead of none; deterministic (a fixed candidate order, one batched capture per
  // distance).
  std::vector<glm::vec3> offsets(points.size(), glm::vec3(0.0f));
  if (options.maxPushOut > 0.0f) {
    std::vector<glm::vec3> dirs;
    for (int z = -1; z <= 1; ++z)
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
          if (x || y || z) dirs.push_back(glm::normalize(glm::vec3(float(x), float(y), float(z))));
    // Axes first, then edges, then corners: the shortest way out of a wall is usually straight.
    std::stable_sort(dirs.begin(), dirs.end(), [](const glm::vec3& a, const glm::vec3& b) {
      auto zeros = [](const glm::vec3& d) { return int(d.x == 0.0f) + int(d.y == 0.0f) + int(d.z == 0.0f); };
      return zeros(a) > zeros(b);
    });
    std::vector<size_t> pending;
    std::vector<float> spacingOf(points.size(), 0.0f);
    {
      size_t k = 0;
      for (const ProbeGridLayout& g : placement->grids)
        for (size_t i = 0; i < g.probeCount(); ++i, ++k) {
          spacingOf[k] = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
          if (share[k] > options.maxBackFaceShare) pending.push_back(k);
        }
    }
    for (float f : {0.3f, 0.6f, 0.9f}) {
      if (pending.empty()) break;
      std::vector<CapturePoint> candidates;
      for (size_t k : pending)
        for (const glm::vec3& d : dirs)
          candidates.push_back({points[k].position + d * (f * options.maxPushOut / 0.9f * spacingOf[k]),
                                glm::vec3(0.0f, 1.0f, 0.0f), true});
      CaptureResult r = capture.capture(candidates, backFaces, co);
      bake.rays += r.stats.rays;
      std::vector<size_t> still;
      for (size_t p = 0; p < pending.size(); ++p) {
        const size_t k = pending[p];
        bool moved = false;
        for (size_t d = 0; d < dirs.size() && !moved; ++d) {
          const size_t c = p * dirs.size() + d;
          const float sc = shareOf(r, c);
          if (sc <= options.maxBackFaceShare) {
            offsets[k] = candidates[c].position - points[k].position;
            points[k].position = candidates[c].position;
            share[k] = sc;
            moved = true;
          }
        }
        if (moved) ++bake.movedProbes;
        else still.push_back(k);
      }
      pending = std::move(still);
    }
  }

  co.cubeResolution = options.cubeResolution;
  co.progress = options.progress;
  CaptureResult lit = capture.capture(points, finalRadiance, co);
  bake.rays += validity.stats.rays + lit.stats.rays;

  std::vector<glm::vec3> positions(points.size());
  for (size_t i = 0; i < points.size(); ++i) positions[i] = points[i].position;
  std::vector<float> shadow;
  if (sunVisibility) {
    shadow.resize(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      const float v = sunVisibility(positions[i]);
      shadow[i] = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 1.0f;  // a broken test darkens nothing
    }
  } else {
    shadow = traceSunVisibility(scene, capture, positions, co.normalOffset, options.threads);
    bake.rays += scene.sun() ? points.size() : 0;
  }

  size_t next = 0;
  for (const ProbeGridLayout& layout : placement->grids) {
    BakedProbeGrid g;
    g.layout = layout;
    const size_t n = layout.probeCount();
    g.sh.assign(lit.sh.begin() + long(next), lit.sh.begin() + long(next + n));
    g.shadow.assign(shadow.begin() + long(next), shadow.begin() + long(next + n));
    g.valid.resize(n);
    g.backFaceShare.resize(n);
    g.offset.assign(offsets.begin() + long(next), offsets.begin() + long(next + n));
    for (size_t i = 0; i < n; ++i) {
      g.backFaceShare[i] = share[next + i];
      g.valid[i] = g.backFaceShare[i] > options.maxBackFaceShare ? 0 : 1;
      if (!g.valid[i]) ++bake.invalidProbes;
      if (g.shadow[i] < 0.5f) ++bake.shadowedProbes;
    }
    next += n;
    bake.grids.push_back(std::move(g));
  }
  if (bake.movedProbes)
    bake.notes.push_back("probes: " + std::to_string(bake.movedProbes) + " of " + std::to_string(bake.probes) +
                         " pushed out of geometry (captured up to " + std::to_string(int(options.maxPushOut * 100.0f + 0.5f)) +
                         " % of a spacing from their lattice point), " + std::to_string(bake.invalidProbes) +
                         " left invalid");
  if (bake.invalidProbes == bake.probes)
    bake.warnings.push_back(name + ": every probe is inside geometry (more than " +
                            std::to_string(int(options.maxBackFaceShare * 100.0f)) +
                            " % back faces); probe-lit objects will be black");
  bake.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return bake;
}

}  // namespace glim::cook
