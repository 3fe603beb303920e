// Automatic lightmap UVs (cooker/unwrap) on FlightHelmet (../shared/assets/khronos,
// no TEXCOORD_1, 94,722 triangles) and on a generated 1M-triangle terrain: time, charts,
// L2/L∞ stretch (Sander et al. 2001), occupancy of the charts' layouts and of the atlas.
//
// build/bin/bench_unwrap [--threads T] [--texels-per-meter X] [--terrain N] [--cone DEGREES] [--max-chart-stretch S] [--skip-helmet] [--skip-terrain]
//
// Occupancy: "charts" = the charts' own area in texels / the layouts' texels; "touched
// texels" = the texels the charts touch (their conservative raster: what the texel
// stage fills) / the layouts' texels; "rects" = the charts' rectangles / the layouts' texels; "atlas"
// = the charts' area / the atlas pages' texels after packAtlas (every instance's layout
// placed with the atlas's own padding). Peak memory is the process's maximum resident set.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "cooker/atlas/atlas.h"
#include "cooker/import/import.h"
#include "cooker/unwrap/unwrap.h"
#include "unwrap_test_meshes.h"

namespace {

using namespace glim::cook;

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
  double texelsPerMeter = 512.0, cone = UnwrapOptions{}.maxConeAngleDegrees, stretch = UnwrapOptions{}.maxChartStretch;
  bool helmet = true, generated = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--texels-per-meter" && i + 1 < argc) texelsPerMeter = std::atof(argv[++i]);
    else if (a == "--terrain" && i + 1 < argc) terrain = std::atoi(argv[++i]);
    else if (a == "--cone" && i + 1 < argc) cone = std::atof(argv[++i]);
    else if (a == "--max-chart-stretch" && i + 1 < argc) stretch = std::atof(argv[++i]);
    else if (a == "--skip-helmet") helmet = false;
    else if (a == "--skip-terrain") generated = false;
    else {
      std::fprintf(stderr, "usage: bench_unwrap [--threads T] [--texels-per-meter X] [--terrain N] [--cone DEGREES] [--max-chart-stretch S] [--skip-helmet] [--skip-terrain]\n");
      return 1;
    }
  }
  std::printf("threads %d, %g texels/m\n", threads, texelsPerMeter);
  if (helmet) {
    const std::string path = std::string(GLIM_SHARED_DIR) + "/assets/khronos/FlightHelmet/glTF/FlightHelmet.gltf";
    if (!std::filesystem::exists(path)) {
      std::printf("FlightHelmet: skipped, %s not found\n", path.c_str());
    } else {
      ImportOptions io;
      io.loadImages = false;
      auto scene = importScene(path, io);
      if (!scene) {
        std::fprintf(stderr, "%s\n", scene.message().c_str());
        return 2;
      }
      const auto start = std::chrono::steady_clock::now();
      Totals t;
      for (size_t m = 0; m < scene->meshes.size(); ++m) {
        // The layout density of the mesh's smallest instance, as prepareLightmaps does.
        double scale = -1.0;
        for (const Instance& inst : scene->instances)
          if (inst.mesh == int(m)) {
            const glm::mat3 l(inst.transform);
            const double s = std::cbrt(std::fabs(double(glm::determinant(l))));
            scale = scale < 0.0 ? s : std::min(scale, s);
          }
        if (scale < 0.0) continue;
        UnwrapOptions o;
        o.texelsPerUnit = texelsPerMeter * scale;
        o.maxConeAngleDegrees = cone;
    o.maxChartStretch = stretch;
        o.maxChartStretch = stretch;
        o.threads = threads;
        auto s = unwrapMesh(scene->meshes[m], o, "mesh " + std::to_string(m));
        if (!s) {
          std::fprintf(stderr, "%s\n", s.message().c_str());
          return 2;
        }
        double area = 0.0;
        for (const Primitive& p : scene->meshes[m].primitives)
          for (size_t i = 0; i + 2 < p.indices.size(); i += 3)
            area += 0.5 * glm::length(glm::cross(p.positions[p.indices[i + 1]] - p.positions[p.indices[i]],
                                                 p.positions[p.indices[i + 2]] - p.positions[p.indices[i]]));
        add(t, *s, area);
        std::printf("  mesh %zu %-20s %6zu tris %5d charts %4d×%-4d L2 %.4f occupancy %.1f %% %.2f s\n", m,
                    scene->meshes[m].name.c_str(), s->triangles, s->charts, s->width, s->height, s->l2Stretch,
                    100.0 * s->occupancy, s->seconds);
      }
      for (Instance& inst : scene->instances) inst.lightmapped = !inst.dynamic;
      AtlasOptions ao;
      ao.texelsPerMeter = float(texelsPerMeter);
      ao.maxPageSize = 4096;
      auto atlas = packAtlas(*scene, ao);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!atlas) {
        std::fprintf(stderr, "%s\n", atlas.message().c_str());
        return 2;
      }
      const double pages = double(atlas->pageCount) * atlas->pageSize * atlas->pageSize;
      print("FlightHelmet", t, seconds, t.chartTexels / pages);
      std::printf("  atlas: %d page(s) of %d², instance rectangles %.1f %%\n", atlas->pageCount, atlas->pageSize,
                  100.0 * atlas->occupancy);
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
    auto s = unwrapMesh(m, o, "terrain");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
