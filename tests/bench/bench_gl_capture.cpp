// The GL raster capture (cooker/capture/gl_capture.h) next to the Embree capture on the same points
// and cube resolution: the gazebo's sky visibility (unit sky, black geometry), bench_capture's 2,000
// points on its triangles (docs/performance.md "GL raster capture"). Prints one row per backend and
// resolution: points/s and rays-equivalent/s (cube texels above the normal: the rays the Embree Cube
// sampler traces; the GL backend shades the same texels), median of --reps runs, and the open-fraction
// RMSE of GL against Embree. Then the GL time per point projected to lightmapper.h's job (255,779
// gazebo texels at hemicube 64, every texel captured: its 131–138 s row without interpolation).
// Run: build/bin/bench_gl_capture [--points 2000] [--reps 3] [--res 16,32,64] [--batch 512 (points per atlas)]
//      [--embree 0 (GL rows only, no RMSE: for profiling)] [--frame world|normal|twist (CaptureOptions::cubeFrame)]
//      [--clear-per-face 0|1] [--from-solid-angle 0|1] [--half 0|1] [--cull 0|1]: GlCaptureSetup's switches
// llvmpipe's thread count is LP_NUM_THREADS (default: the cores); the Embree rows use 2 threads.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cooker/capture/embree_capture.h"
#include "cooker/capture/gl_capture.h"
#include "cooker/import/import.h"
#include "tests/support/surface_points.h"

using namespace glim::cook;

namespace {

// bench_capture.cpp's points: on the first primitive's triangles, normals from the triangles.
std::vector<CapturePoint> benchPoints(const Scene& s, size_t count) {
  return glim::test::surfacePoints(s.meshes[0].primitives[0], count);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  size_t count = 2000;
  int reps = 3;
  std::vector<int> resolutions = {16, 32, 64};
  GlCaptureSetup setup;
  bool withEmbree = true;
  CubeFrame frame = CubeFrame::World;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--points") count = size_t(std::atol(argv[i + 1]));
    else if (a == "--embree") withEmbree = std::atoi(argv[i + 1]) != 0;
    else if (a == "--clear-per-face") setup.clearPerFace = std::atoi(argv[i + 1]) != 0;
    else if (a == "--from-solid-angle") setup.projectFromSolidAngle = std::atoi(argv[i + 1]) != 0;
    else if (a == "--half") setup.halfFloatAtlas = std::atoi(argv[i + 1]) != 0;
    else if (a == "--cull") setup.cullClusters = std::atoi(argv[i + 1]) != 0;
    else if (a == "--batch") setup.maxPointsPerBatch = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--frame") {
      const std::string f = argv[i + 1];
      frame = f == "normal" ? CubeFrame::Normal : f == "twist" ? CubeFrame::Twisted : CubeFrame::World;
      if (f != "world" && f != "normal" && f != "twist") { std::fprintf(stderr, "--frame world|normal|twist\n"); return 2; }
    } else if (a == "--reps") reps = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--res") {
      resolutions.clear();
      std::stringstream ss(argv[i + 1]);
      for (std::string t; std::getline(ss, t, ',');) resolutions.push_back(std::atoi(t.c_str()));
    }
  }
  const std::string path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
  if (!std::filesystem::exists(path)) {
    std::printf("no %s (../shared absent): nothing to measure\n", path.c_str());
    return 0;
  }
  auto scene = importScene(path);
  if (!scene) { std::fprintf(stderr, "%s\n", scene.message().c_str()); return 1; }
  auto gl = GlCapture::create(*scene, setup);
  if (!gl) { std::fprintf(stderr, "%s\n", gl.message().c_str()); return 1; }
  GlRadianceScene field;
  field.sky = glm::vec3(1.0f);
  if (glim::Status s = (*gl)->setRadiance(field); !s) { std::fprintf(stderr, "%s\n", s.message().c_str()); return 1; }
  auto embree = makeEmbreeCapture(*scene);
  if (!embree) { std::fprintf(stderr, "%s\n", embree.message().c_str()); return 1; }
  const std::vector<CapturePoint> pts = benchPoints(*scene, count);
  std::printf("gazebo, %zu points, unit sky, black geometry; GL: %s\n", pts.size(), (*gl)->deviceInfo().c_str());
  std::printf("| backend | res | rays-eq per point | median s | points/s | rays-eq/s | open-fraction RMSE vs Embree |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const RadianceFn sky = [](const SurfaceHit& h, const glm::vec3&) {
    return h.kind == SurfaceHit::Kind::Miss ? glm::vec3(1.0f) : glm::vec3(0.0f);
  };
  const double norm = 0.28209479177387814 * 2.0 * 3.14159265358979323846;
  for (int n : resolutions) {
    CaptureOptions o;
    o.cubeResolution = n;
    o.threads = 2;
    o.cubeFrame = frame;
    CaptureResult ref;
    for (int occlusion = 1; withEmbree && occlusion >= 0; --occlusion) {
      o.occlusionOnly = occlusion == 1;
      std::vector<double> t;
      for (int r = 0; r < reps; ++r) {
        const auto start = std::chrono::steady_clock::now();
        ref = (*embree)->capture(pts, sky, o);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
      const double s = median(t);
      std::printf("| Embree, 2 threads, %s | %d | %.0f | %.3f | %.0f | %.2f M | |\n",
                  occlusion ? "occlusion rays" : "closest hits", n, double(ref.stats.rays) / double(pts.size()), s,
                  double(pts.size()) / s, double(ref.stats.rays) / s / 1e6);
    }
    std::vector<double> t;
    CaptureResult g;
    for (int r = 0; r < reps; ++r) {
      const auto start = std::chrono::steady_clock::now();
      auto res = (*gl)->capture(pts, o);
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      if (!res) { std::fprintf(stderr, "%s\n", res.message().c_str()); return 1; }
      g = std::move(*res);
    }
    double se = 0.0;
    size_t notFinite = 0;
    for (size_t i = 0; i < pts.size(); ++i)
      for (int k = 0; k < 4; ++k) notFinite += std::isfinite(g.sh[i].c[size_t(k)].x) ? 0 : 1;
    if (notFinite) std::printf("GL: %zu coefficients not finite\n", notFinite);
    for (size_t i = 0; withEmbree && i < pts.size(); ++i) {
      const double d = (g.sh[i].c[0].x - ref.sh[i].c[0].x) / norm;
      se += d * d;
    }
    const double s = median(t);
    std::printf("| GL raster, the context above | %d | %.0f | %.3f | %.0f | %.2f M | %.5f |\n", n,
                double(g.stats.rays) / double(pts.size()), s, double(pts.size()) / s, double(g.stats.rays) / s / 1e6,
                std::sqrt(se / double(pts.size())));
    if (n == 64)
      std::printf("GL at res 64: %.2f ms per point -> %.1f s for lightmapper.h's 255,779 texels, every texel captured\n",
                  1e3 * s / double(pts.size()), s / double(pts.size()) * 255779.0);
  }
  return 0;
}
