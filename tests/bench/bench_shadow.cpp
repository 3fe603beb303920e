// Static-shadow bake benchmark: time and edge error of the DF bake for shadow-map
// resolutions × grid sizes, against the ray-traced reference (Mode::Rays) and the analytic
// edge of tests/support/shadow_scenes.h's plate. Prints a markdown table (docs/static-shadow.md).
// With --level, also a real level: map and DF times, DF against rays, and what one Embree
// ray per map texel would cost instead of the rasteriser.
//   bench_shadow [--runs N] [--threads N] [--half-size METRES] [--level FILE.gltf]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>

#include "cooker/import/import.h"
#include "tests/support/shadow_scenes.h"

namespace {

using namespace glim;
using namespace glim::cook;
using namespace glim::test;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median wall time (ms) of `runs` calls.
double timeMs(int runs, const std::function<void()>& fn) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    auto start = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return median(t);
}

// Largest |distance(a) − distance(b)| over valid texels, millimetres.
double maxDifferenceMm(const TexelSet& texels, const ShadowDistanceField& a, const ShadowDistanceField& b,
                       float half) {
  double worst = 0.0;
  for (size_t pg = 0; pg < texels.pages.size(); ++pg)
    for (size_t i = 0; i < texels.pages[pg].texels.size(); ++i) {
      if (!texels.pages[pg].texels[i].valid()) continue;
      const float da = math::decodeShadowDistance(math::dequantiseShadowDf(a.pages[pg][i]), half);
      const float db = math::decodeShadowDistance(math::dequantiseShadowDf(b.pages[pg][i]), half);
      worst = std::max(worst, double(std::fabs(da - db)) * 1000.0);
    }
  return worst;
}

// DF against the reference on a real level: over texels facing the sun (n·l > 0.05; the others get
// no direct light at run time), the share further apart than `tolerance` metres, and the worst (mm).
struct Agreement {
  double shareOver = 0.0, worstMm = 0.0;
  glm::vec3 worstAt{0.0f};
};
Agreement agreement(const TexelSet& texels, const ShadowDistanceField& a, const ShadowDistanceField& b, float half,
                    glm::vec3 toSun, float tolerance) {
  Agreement r;
  size_t facing = 0, over = 0;
  for (size_t pg = 0; pg < texels.pages.size(); ++pg)
    for (size_t i = 0; i < texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = texels.pages[pg].texels[i];
      if (!t.valid() || glm::dot(t.geometricNormal, toSun) <= 0.05f) continue;
      ++facing;
      const float da = math::decodeShadowDistance(math::dequantiseShadowDf(a.pages[pg][i]), half);
      const float db = math::decodeShadowDistance(math::dequantiseShadowDf(b.pages[pg][i]), half);
      const float diff = std::fabs(da - db);
      if (diff > tolerance) ++over;
      if (diff * 1000.0 > r.worstMm) r.worstMm = diff * 1000.0, r.worstAt = t.position;
    }
  r.shareOver = facing ? double(over) / double(facing) : 0.0;
  return r;
}

int benchLevel(const std::string& path, int runs, int threads) {
  auto imported = importScene(path);
  if (!imported) {
    std::fprintf(stderr, "%s\n", imported.message().c_str());
    return 2;
  }
  Scene& s = *imported;
  if (!s.sun()) addSun(s, {0.3f, -1.0f, 0.2f});
  AtlasOptions ao;
  ao.texelsPerMeter = s.texelsPerMeter.value_or(4.0f);
  auto atlas = packAtlas(s, ao);
  if (!atlas) {
    std::fprintf(stderr, "%s\n", atlas.message().c_str());
    return 2;
  }
  TexelSet texels = rasterizeTexels(s, *atlas);
  auto capture = makeEmbreeCapture(s);
  if (!capture) {
    std::fprintf(stderr, "%s\n", capture.message().c_str());
    return 2;
  }
  BackFaceOptions bo;  // as the bake: texels inside geometry are invalid, dilated over
  bo.threads = threads;
  invalidateBackFacingTexels(texels, **capture, bo);
  const glm::vec3 toSun = -glm::normalize(s.sun()->direction);
  size_t triangles = 0;
  for (const Instance& inst : s.instances)
    if (!inst.dynamic && inst.mesh >= 0)
      for (const Primitive& p : s.meshes[size_t(inst.mesh)].primitives) triangles += p.triangleCount();
  std::printf("\n%s: %zu static triangles, %zu valid texels on %d page(s) of %d², S = 8, %d run(s)\n\n", path.c_str(),
              triangles, texels.stats().valid(), atlas->pageCount, atlas->pageSize, runs);
  DistanceFieldOptions o;
  o.threads = threads;
  DistanceFieldOptions ro = o;
  ro.mode = DistanceFieldOptions::Mode::Rays;
  ShadowDistanceField reference;
  const double raysMs = timeMs(runs, [&] { reference = *bakeShadowDistanceField(s, texels, nullptr, capture->get(), ro); });
  std::printf("| mode | map | map ms | DF ms | rays traced | sun-facing texels off the reference by > 2 map texels + 4 mm | worst (mm) |\n"
              "|---|---|---|---|---|---|---|\n");
  std::printf("| rays | - | - | %.0f | %llu | 0 | 0 |\n", raysMs, static_cast<unsigned long long>(reference.stats.rays));
  for (int resolution : {1024, 2048, 4096, 8192}) {
    ShadowMapOptions mo;
    mo.resolution = resolution;
    mo.threads = threads;
    std::optional<ShadowMap> map;
    const double mapMs = timeMs(runs, [&] {
      map.reset();
      map = *renderSunShadowMap(s, mo);
    });
    const float tolerance = 2.0f * map->texelSize + 0.004f;
    for (bool clip : {true, false}) {
      DistanceFieldOptions mo8 = o;
      mo8.clipHiddenSamples = clip;
      ShadowDistanceField df;
      const double ms = timeMs(runs, [&] {
        df = *bakeShadowDistanceField(s, texels, &*map, clip ? capture->get() : nullptr, mo8);
      });
      Agreement ag = agreement(texels, df, reference, 0.5f * o.squareSize, toSun, tolerance);
      std::printf("| map%s | %d | %.0f | %.0f | %llu | %.2f %% | %.0f at (%.2f, %.2f, %.2f) |\n", clip ? "" : ", no clipping",
                  resolution, mapMs, ms, static_cast<unsigned long long>(df.stats.rays), 100.0 * ag.shareOver, ag.worstMm,
                  ag.worstAt.x, ag.worstAt.y, ag.worstAt.z);
    }
    if (resolution == 2048) {
      // The alternative map: one occlusion ray per texel centre (a lower bound: a depth map needs the hit distance).
      std::vector<ShadowRay> rays;
      rays.reserve(size_t(resolution) * size_t(resolution));
      for (int y = 0; y < resolution; ++y)
        for (int x = 0; x < resolution; ++x) {
          const glm::vec2 uv = map->origin + (glm::vec2(float(x), float(y)) + 0.5f) * map->texelSize;
          rays.push_back({map->right * uv.x + map->up * uv.y + map->direction * (map->depthOrigin - 1.0f), map->direction,
                          1e30f});
        }
      const double rayMapMs = timeMs(runs, [&] { (void)(*capture)->occluded(rays, threads); });
      std::printf("| (one Embree occlusion ray per map texel) | %d | %.0f | - | %zu | - |\n", resolution, rayMapMs,
                  rays.size());
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3, threads = 0;
  float halfSize = 12.0f;
  std::string level;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--half-size")) halfSize = float(std::atof(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--level")) level = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: bench_shadow [--runs N] [--threads N] [--half-size METRES] [--level FILE.gltf]\n");
      return 2;
    }
  }
  // The edge's error depends on where it falls inside a map texel: four plate-edge positions.
  const float plateEdges[] = {0.37f, 0.441f, 0.513f, 0.589f};
  const float plateHeight = 2.0f;
  const glm::vec3 sunDirection{0.2f, -1.0f, 0.15f};
  struct Case {
    Scene scene;
    ShadowBake bake;
    float truth = 0.0f;
  };
  std::vector<Case> cases(std::size(plateEdges));
  for (size_t c = 0; c < cases.size(); ++c) {
    Scene& s = cases[c].scene;
    s.sourcePath = "bench_edge.gltf";
    addShadowGround(s, halfSize);
    addPlate(s, -halfSize - 2.0f, plateEdges[c], plateHeight, halfSize + 2.0f);
    addSun(s, sunDirection);
    cases[c].bake = prepareShadowBake(s);
    if (!cases[c].bake.capture) {
      std::fprintf(stderr, "bench_shadow: no Embree capture\n");
      return 2;
    }
    cases[c].truth = analyticEdgeX(plateEdges[c], plateHeight, sunDirection);
  }
  std::printf("ground %.0f m x %.0f m, %zu valid texels (4 texels/m), %zu edge positions, %d run(s), median times "
              "(first edge position)\n\n",
              2 * halfSize, 2 * halfSize, cases[0].bake.texels.stats().valid(), cases.size(), runs);

  // One DF configuration over every edge position: median time of the first, error over all.
  struct Row {
    double ms = 0.0;
    float mean = 0.0f, max = 0.0f;
    double diffMm = 0.0;
  };
  auto measure = [&](const std::vector<const ShadowMap*>& maps, const DistanceFieldOptions& o,
                     const std::vector<ShadowDistanceField>* reference, std::vector<ShadowDistanceField>* keep) {
    Row row;
    for (size_t c = 0; c < cases.size(); ++c) {
      const ShadowBake& b = cases[c].bake;
      const RadianceCapture* capture = o.mode == DistanceFieldOptions::Mode::Rays || o.clipHiddenSamples
                                           ? b.capture.get() : nullptr;
      ShadowDistanceField df;
      auto bakeOnce = [&] { df = *bakeShadowDistanceField(cases[c].scene, b.texels, maps[c], capture, o); };
      if (c == 0) row.ms = timeMs(runs, bakeOnce);
      else bakeOnce();
      EdgeError e = measureEdge(b.texels, b.atlas.entries[0], df.pages[0], cases[c].truth);
      row.mean += e.meanTexels / float(cases.size());
      row.max = std::max(row.max, e.maxTexels);
      if (reference) row.diffMm = std::max(row.diffMm, maxDifferenceMm(b.texels, df, (*reference)[c], 0.5f * o.squareSize));
      if (keep) keep->push_back(std::move(df));
    }
    return row;
  };

  const int grids[] = {4, 8, 12, 16};
  std::vector<std::vector<ShadowDistanceField>> reference(std::size(grids));
  std::printf("| mode | map | S | map ms | DF ms | edge err mean / max (texels) | max abs(DF - rays) (mm) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (size_t g = 0; g < std::size(grids); ++g) {
    DistanceFieldOptions o;
    o.mode = DistanceFieldOptions::Mode::Rays;
    o.gridSamples = grids[g];
    o.threads = threads;
    Row r = measure(std::vector<const ShadowMap*>(cases.size(), nullptr), o, nullptr, &reference[g]);
    std::printf("| rays | - | %d | - | %.0f | %.3f / %.3f | 0 |\n", grids[g], r.ms, r.mean, r.max);
  }
  for (int resolution : {1024, 2048, 4096, 8192}) {
    ShadowMapOptions mo;
    mo.resolution = resolution;
    mo.threads = threads;
    std::vector<ShadowMap> maps;
    const double mapMs = timeMs(runs, [&] { ShadowMap m = *renderSunShadowMap(cases[0].scene, mo); });
    for (const Case& c : cases) maps.push_back(*renderSunShadowMap(c.scene, mo));
    std::vector<const ShadowMap*> mapPointers;
    for (const ShadowMap& m : maps) mapPointers.push_back(&m);
    for (size_t g = 0; g < std::size(grids); ++g) {
      DistanceFieldOptions o;
      o.gridSamples = grids[g];
      o.threads = threads;
      Row r = measure(mapPointers, o, &reference[g], nullptr);
      std::printf("| map | %d | %d | %.0f | %.0f | %.3f / %.3f | %.1f |\n", resolution, grids[g], mapMs, r.ms, r.mean,
                  r.max, r.diffMm);
    }
    DistanceFieldOptions o;
    o.clipHiddenSamples = false;
    o.threads = threads;
    Row r = measure(mapPointers, o, &reference[1], nullptr);
    std::printf("| map, no clipping | %d | 8 | %.0f | %.0f | %.3f / %.3f | %.1f |\n", resolution, mapMs, r.ms, r.mean,
                r.max, r.diffMm);
    std::fflush(stdout);
  }
  return level.empty() ? 0 : benchLevel(level, runs, threads);
}
