// Times the probe stage on a real level, as the bake runs it: import -> atlas ->
// texels -> lightmap radiosity (for the final lighting) -> probes -> level payloads.
//   bench_probes_bake LEVEL.gltf [--texels-per-meter T] [--cube N] [--threads N] [--csv PATH]
// Prints the grid, invalid and shadowed counts, rays and seconds per stage.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cooker/capture/embree_capture.h"
#include "cooker/import/import.h"
#include "cooker/probes/bake_probes.h"
#include "cooker/probes/encode_probes.h"
#include "cooker/probes/probes_csv.h"
#include "cooker/radiosity/radiosity.h"

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int usage() {
  std::fprintf(stderr, "usage: bench_probes_bake LEVEL.gltf [--texels-per-meter T] [--cube N] [--threads N] [--csv PATH]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glim::cook;
  if (argc < 2) return usage();
  const std::string path = argv[1];
  float tpm = 0.0f;
  int cube = 32, threads = 0;
  std::string csv;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();  // every option takes a value
    char* end = nullptr;
    if (a == "--texels-per-meter") tpm = std::strtof(argv[++i], &end);
    else if (a == "--cube") cube = int(std::strtol(argv[++i], &end, 10));
    else if (a == "--threads") threads = int(std::strtol(argv[++i], &end, 10));
    else if (a == "--csv") { csv = argv[++i]; continue; }
    else return usage();
    if (!end || *end != '\0') return usage();
  }

  auto t = std::chrono::steady_clock::now();
  auto scene = importScene(path);
  if (!scene) { std::fprintf(stderr, "%s\n", scene.message().c_str()); return 2; }
  std::printf("import           %8.3f s\n", since(t));

  t = std::chrono::steady_clock::now();
  AtlasOptions ao;
  ao.texelsPerMeter = tpm > 0.0f ? tpm : scene->texelsPerMeter.value_or(4.0f);
  auto atlas = packAtlas(*scene, ao);
  if (!atlas) { std::fprintf(stderr, "%s: %s\n", path.c_str(), atlas.message().c_str()); return 2; }
  auto capture = makeEmbreeCapture(*scene);
  if (!capture) { std::fprintf(stderr, "%s: %s\n", path.c_str(), capture.message().c_str()); return 2; }
  TexelSet texels = rasterizeTexels(*scene, *atlas);
  BackFaceOptions bo;
  bo.threads = threads;
  bo.normalOffset = defaultNormalOffset(*scene);
  invalidateBackFacingTexels(texels, **capture, bo);
  RadiosityOptions ro;
  ro.cubeResolution = 16;
  ro.threads = threads;
  LightmapLighting lighting = bakeLightmap(*scene, *atlas, texels, **capture, ro);
  std::printf("lightmap         %8.3f s  (%.1f texels/m, cube 16, %zu passes)\n", since(t), double(ao.texelsPerMeter),
              lighting.passes.size());

  t = std::chrono::steady_clock::now();
  ProbeBakeOptions po;
  po.cubeResolution = cube;
  po.threads = threads;
  auto bake = bakeProbes(*scene, **capture, finalRadiance(*scene, *atlas, lighting), {}, po);
  if (!bake) { std::fprintf(stderr, "%s\n", bake.message().c_str()); return 2; }
  const double probeSeconds = since(t);
  t = std::chrono::steady_clock::now();
  ProbeEncodeStats stats;
  const auto grids = makeProbeGrids(*bake, &stats);
  const double encodeSeconds = since(t);
  for (const std::string& n : bake->notes) std::printf("%s\n", n.c_str());
  for (const std::string& w : bake->warnings) std::printf("warning: %s\n", w.c_str());
  if (!stats.warning().empty()) std::printf("warning: %s\n", stats.warning().c_str());
  std::printf("probes           %8.3f s  (%zu probes in %zu grid(s), cube %d, %llu rays, %.2f Mrays/s)\n", probeSeconds,
              bake->probes, grids.size(), cube, static_cast<unsigned long long>(bake->rays),
              probeSeconds > 0.0 ? double(bake->rays) / probeSeconds * 1e-6 : 0.0);
  std::printf("  invalid %zu, shadowed %zu, filled %zu\n", bake->invalidProbes, bake->shadowedProbes, stats.filled);
  std::printf("encode           %8.3f s  (%zu bytes of payload)\n", encodeSeconds, bake->probes * 16);
  if (!csv.empty()) {
    if (auto s = writeProbesCsv(csv, *bake); !s) { std::fprintf(stderr, "%s\n", s.message().c_str()); return 2; }
  }
  return 0;
}
