// Automatic lightmap UVs (cooker/unwrap) on FlightHelmet (../shared/assets/khronos,
// no TEXCOORD_1, 94,722 triangles) and on a generated 1M-triangle terrain: time, charts,
// L2/L∞ stretch (Sander et al. 2001), and the lightmap atlas's occupancy.
//
// build/bin/bench_unwrap [--threads T] [--texels-per-meter X] [--lightmap-budget TEXELS] [--target ios|mac|pc]
//                        [--terrain N] [--cone DEGREES] [--max-chart-stretch S] [--skip-helmet] [--skip-terrain]
// (--cone and --max-chart-stretch apply to the terrain; FlightHelmet keeps the bake's defaults)
//
// FlightHelmet goes through the bake's own path (cooker/plan prepareLightmaps: the meshes'
// charts packed into one shared layout, the atlas's page sized to it) twice: at
// --texels-per-meter (default 512) and at the target's default lightmap budget (or
// --lightmap-budget). Occupancy = the texel stage's valid texels (covered + conservative,
// rasterizeTexels, before the back-face test) / the atlas pages' texels; "chart area" = the
// charts' own area in texels / the pages' texels. The terrain: charts of one mesh packed into
// its own layout at 8 texels/m ("occupancy charts" = chart area / layout, "touched texels" =
// the texels the charts touch / layout). Peak memory is the process's maximum resident set.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "cooker/atlas/atlas.h"
#include "cooker/atlas/count_texels.h"
#include "cooker/import/import.h"
#include "cooker/pack/target_profile.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/texels/texels.h"
#include "cooker/unwrap/unwrap.h"
#include "unwrap_test_meshes.h"

namespace {

using namespace glim::cook;

// User + system time of the process (every thread), seconds.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;
}

struct Totals {
  int charts = 0;
  double chartTexels = 0.0, touchedTexels = 0.0, rectTexels = 0.0, layoutTexels = 0.0;
  double l2Weighted = 0.0, weight = 0.0, lInf = 0.0;
  size_t triangles = 0, lscm = 0, projected = 0, folded = 0;
  double unwrapSeconds = 0.0;
};

void add(Totals& t, const UnwrapStats& s, double area) {
  const double layout = double(s.width) * double(s.height);
  t.charts += s.charts;
  t.chartTexels += s.occupancy * layout;
  t.rectTexels += s.rectOccupancy * layout;
  t.touchedTexels += s.texelOccupancy * layout;
  t.layoutTexels += layout;
  t.l2Weighted += s.l2Stretch * s.l2Stretch * area;
  t.weight += area;
  t.lInf = std::max(t.lInf, s.lInfStretch);
  t.triangles += s.triangles;
  t.lscm += s.lscmCharts;
  t.projected += s.projectedCharts;
  t.folded += s.foldedCharts;
  t.unwrapSeconds += s.seconds;
}

void print(const char* name, const Totals& t, double seconds, double atlasOccupancy) {
  std::printf("%-14s %9zu tris  %7.2f s  %6d charts (%zu LSCM, %zu planar, %zu folded->projected)  L2 %.4f  Linf %.3f  "
              "occupancy charts %.1f %%, touched texels %.1f %%, rects %.1f %%, atlas %.1f %%  peak %.0f MiB\n",
              name, t.triangles, seconds, t.charts, t.lscm, t.projected, t.folded,
              std::sqrt(t.l2Weighted / std::max(t.weight, 1e-30)), t.lInf, 100.0 * t.chartTexels / t.layoutTexels,
              100.0 * t.touchedTexels / t.layoutTexels, 100.0 * t.rectTexels / t.layoutTexels, 100.0 * atlasOccupancy, peakMiB());
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 2, terrain = 708;
  double budget = 0.0;
  glim::format::Target target = glim::format::Target::Pc;
  double texelsPerMeter = 512.0, cone = UnwrapOptions{}.maxConeAngleDegrees, stretch = UnwrapOptions{}.maxChartStretch;
  bool helmet = true, generated = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--texels-per-meter" && i + 1 < argc) texelsPerMeter = std::atof(argv[++i]);
    else if (a == "--terrain" && i + 1 < argc) terrain = std::atoi(argv[++i]);
    else if (a == "--lightmap-budget" && i + 1 < argc) budget = std::atof(argv[++i]);
    else if (a == "--target" && i + 1 < argc) {
      auto t = glim::pack::parseTarget(argv[++i]);
      if (!t) {
        std::fprintf(stderr, "--target: ios, mac or pc\n");
        return 1;
      }
      target = *t;
    }
    else if (a == "--cone" && i + 1 < argc) cone = std::atof(argv[++i]);
    else if (a == "--max-chart-stretch" && i + 1 < argc) stretch = std::atof(argv[++i]);
    else if (a == "--skip-helmet") helmet = false;
    else if (a == "--skip-terrain") generated = false;
    else {
      std::fprintf(stderr, "usage: bench_unwrap [--threads T] [--texels-per-meter X] [--lightmap-budget TEXELS] [--target ios|mac|pc] [--terrain N] [--cone DEGREES] [--max-chart-stretch S] [--skip-helmet] [--skip-terrain]\n");
      return 1;
    }
  }
  std::printf("threads %d, %g texels/m, lightmap budget %s, target %s\n", threads, texelsPerMeter,
              budget > 0.0 ? std::to_string(std::llround(budget)).c_str() : "the target's default",
              glim::format::targetName(target));
  if (helmet) {
    const std::string path = std::string(GLIM_SHARED_DIR) + "/assets/khronos/FlightHelmet/glTF/FlightHelmet.gltf";
    if (!std::filesystem::exists(path)) {
      std::printf("FlightHelmet: skipped, %s not found\n", path.c_str());
    } else {
      ImportOptions io;
      io.loadImages = false;
      auto imported = importScene(path, io);
      if (!imported) {
        std::fprintf(stderr, "%s\n", imported.message().c_str());
        return 2;
      }
      // The bake's own path (prepareLightmaps): at the given density, and at the target's
      // default lightmap budget (or --lightmap-budget).
      for (int run = 0; run < 2; ++run) {
        Scene scene = *imported;
        BakeOptions bo;
        bo.threads = threads;
        bo.pack.target = target;
        if (run == 0) bo.texelsPerMeter = float(texelsPerMeter);
        else bo.lightmapBudget = budget;
        const auto start = std::chrono::steady_clock::now();
        const double cpuStart = cpuSeconds();
        auto prepared = prepareLightmaps(scene, bo);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = cpuSeconds() - cpuStart;
        if (!prepared) {
          std::fprintf(stderr, "%s\n", prepared.message().c_str());
          return 2;
        }
        Totals t;
        for (const UnwrappedMesh& u : prepared->unwrapped) {
          double area = 0.0;
          for (const Primitive& p : scene.meshes[size_t(u.mesh)].primitives)
            for (size_t i = 0; i + 2 < p.indices.size(); i += 3)
              area += 0.5 * glm::length(glm::cross(p.positions[p.indices[i + 1]] - p.positions[p.indices[i]],
                                                   p.positions[p.indices[i + 2]] - p.positions[p.indices[i]]));
          add(t, u.stats, area);
          if (run == 0)
            std::printf("  mesh %d %-20s %6zu tris %5d charts  L2 %.4f\n", u.mesh, scene.meshes[size_t(u.mesh)].name.c_str(),
                        u.stats.triangles, u.stats.charts, u.stats.l2Stretch);
        }
        AtlasOptions ao;
        ao.texelsPerMeter = prepared->density.texelsPerMeter;
        ao.maxPageSize = int(glim::pack::targetProfile(target).maxLightmapPage);
        auto atlas = packAtlas(scene, ao);
        if (!atlas) {
          std::fprintf(stderr, "%s\n", atlas.message().c_str());
          return 2;
        }
        // The texel stage's own count (covered + conservative), against the predictor's.
        const size_t predicted = countAtlasTexels(scene, *atlas);
        const TexelStats ts = rasterizeTexels(scene, *atlas).stats();
        const double pageTexels = double(atlas->pageCount) * atlas->pageSize * atlas->pageSize;
        // Layout figures: the shared layout counts once.
        const UnwrapStats& any = prepared->unwrapped.empty() ? UnwrapStats{} : prepared->unwrapped[0].stats;
        std::printf("FlightHelmet at %s: %.1f texels/m, %d charts, layout %d×%d, L2 %.4f, Linf %.3f; atlas %d page(s) of %d², "
                    "%zu valid texels (predicted %zu): occupancy %.1f %% (chart area %.1f %%); prepareLightmaps %.2f s wall, "
                    "%.2f s CPU, %d densities tried; peak %.0f MiB\n",
                    run == 0 ? "--texels-per-meter" : "the lightmap budget", double(prepared->density.texelsPerMeter), t.charts,
                    any.width, any.height, std::sqrt(t.l2Weighted / std::max(t.weight, 1e-30)), t.lInf, atlas->pageCount,
                    atlas->pageSize, ts.valid(), predicted, 100.0 * double(ts.valid()) / pageTexels,
                    100.0 * t.chartTexels / pageTexels, seconds, cpu, prepared->density.steps, peakMiB());
      }
    }
  }
  if (generated) {
    Mesh m = glim::cook::test::terrainMesh(terrain, 100.0f, 3.0f);
    Totals t;
    UnwrapOptions o;
    o.texelsPerUnit = 8.0;
    o.maxConeAngleDegrees = cone;
    o.maxChartStretch = stretch;
    o.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = cpuSeconds();
    auto s = unwrapMesh(m, o, "terrain");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("  unwrap: %.2f s CPU\n", cpuSeconds() - cpuStart);
    if (!s) {
      std::fprintf(stderr, "%s\n", s.message().c_str());
      return 2;
    }
    add(t, *s, 1.0);
    std::printf("  layout %d×%d at %g texels/m\n", s->width, s->height, s->texelsPerUnit);
    print("terrain", t, seconds, s->occupancy);
  }
  return 0;
}
