// Convergence of the bounces in a bright closed room (docs/performance.md "Bright room"): a
// Cornell-like 2 m box, every wall white (albedo 0.9), one emissive patch under the ceiling,
// two white blocks on the floor. Light escapes nowhere, so the passes decay by about 0.9 each:
// the case where the plain series needs many passes.
//
// build/bin/bench_bright_room [--runs N] [--threads T] [--res R] [--texels-per-meter X]
//                             [--later-pass-rays F] [--eps 1e-2,3e-3,...] [--ref-bounces N]
//
// Rows: the plain series (equal rays per pass, auto stops when a pass adds < ε) and the
// converging bounces (geometric tail + fewer rays on reflected-light passes), and the same with
// the tail's earlier rule (only settled series, no ceiling from the scene), each at every ε
// of the ladder, in one run; per row the median wall time of the bake's radiosity, its passes,
// rays in first-pass equivalents, and its error against the converged solution: the plain
// series with --ref-bounces fixed passes and the same first pass (same seed and rays), so the
// error is what the bounces leave, not the first pass's noise. "time to 1 %" per strategy is
// the fastest row whose RMS relative error per texel is at most 1 %.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/scene_builders.h"
#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/texels/texels.h"
#include "runtime/math/color.h"

namespace {

using namespace glim::cook;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<double> parseList(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(std::atof(item.c_str()));
  return out;
}

// A downward-facing emissive square of half-size h at height y (lightmapped like the walls).
void addCeilingPatch(Scene& s, float y, float h, int material) {
  Primitive p;
  p.positions = {{-h, y, -h}, {h, y, -h}, {h, y, h}, {-h, y, h}};
  p.normals.assign(4, {0, -1, 0});
  p.uv1 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = material;
  Mesh m;
  m.primitives.push_back(p);
  s.meshes.push_back(m);
  Instance inst;
  inst.mesh = int(s.meshes.size() - 1);
  inst.lightmapped = true;
  s.instances.push_back(inst);
}

Scene brightRoom() {
  Scene s;
  const int white = glim::test::addMaterial(s, glm::vec3(0.9f));
  const int lamp = glim::test::addMaterial(s, glm::vec3(0.9f), glm::vec3(20.0f));
  glim::test::addBox(s, {-1, 0, -1}, {1, 2, 1}, /*inward=*/true, white);
  addCeilingPatch(s, 1.98f, 0.25f, lamp);
  glim::test::addBox(s, {-0.7f, 0.0f, -0.6f}, {-0.1f, 1.2f, 0.0f}, /*inward=*/false, white);  // the tall block
  glim::test::addBox(s, {0.15f, 0.0f, 0.1f}, {0.7f, 0.6f, 0.65f}, /*inward=*/false, white);   // the short one
  return s;
}

struct Row {
  std::string strategy;
  double epsilon = 0.0;
  double seconds = 0.0;
  size_t passes = 0;
  double firstPasses = 0.0;  // all passes' rays / the first pass's
  double rmsRel = 0.0, maxRel = 0.0, meanErr = 0.0;
};

int usage(const char* why) {
  std::fprintf(stderr,
               "bench_bright_room: %s\nusage: bench_bright_room [--runs N] [--threads T] [--res R] [--texels-per-meter X]\n"
               "         [--later-pass-rays F] [--eps 1e-2,3e-3,...] [--ref-bounces N]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3, threads = 2, res = 16, refBounces = 200;
  float texelsPerMeter = 8.0f;
  double laterPassRays = 0.25;
  std::vector<double> ladder = {1e-2, 3e-3, 1e-3, 3e-4, 1e-4};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const char* v = argv[++i];
    if (a == "--runs") runs = std::max(1, std::atoi(v));
    else if (a == "--threads") threads = std::max(1, std::atoi(v));
    else if (a == "--res") res = std::max(2, std::atoi(v));
    else if (a == "--texels-per-meter") texelsPerMeter = float(std::atof(v));
    else if (a == "--later-pass-rays") laterPassRays = std::atof(v);
    else if (a == "--eps") ladder = parseList(v);
    else if (a == "--ref-bounces") refBounces = std::max(1, std::atoi(v));
    else return usage(("unknown option " + a).c_str());
  }

  const Scene scene = brightRoom();
  AtlasOptions ao;
  ao.texelsPerMeter = texelsPerMeter;
  auto atlas = packAtlas(scene, ao);
  auto capture = makeEmbreeCapture(scene);
  if (!atlas || !capture) return usage("the room does not pack or build");
  TexelSet texels = rasterizeTexels(scene, *atlas);
  BackFaceOptions bo;
  bo.threads = threads;
  bo.normalOffset = defaultNormalOffset(scene);
  invalidateBackFacingTexels(texels, **capture, bo);

  RadiosityOptions base;
  base.sampler = CaptureSampler::Hemisphere;
  base.cubeResolution = res;
  base.interpolationPasses = 2;
  base.interpolationThreshold = 0.05f;
  base.threads = threads;

  auto irradiance = [&](const RadiosityOptions& ro, double* seconds, LightmapLighting* keep) {
    const auto t0 = std::chrono::steady_clock::now();
    LightmapLighting l = bakeLightmap(scene, *atlas, texels, **capture, ro);
    if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto e = accumulatedIrradiance(l, texels);
    if (keep) *keep = std::move(l);
    return e;
  };

  RadiosityOptions refOptions = base;
  refOptions.bounces = refBounces;
  double refSeconds = 0.0;
  const auto ref = irradiance(refOptions, &refSeconds, nullptr);
  std::printf("bright room: %zu valid texels, hemisphere %d rows (%d rays), interpolation 2 (0.05), %d threads, "
              "%d runs; reference: the plain series with %d bounces (%.1f s)\n",
              texels.stats().valid(), res, 3 * res * res, threads, runs, refBounces, refSeconds);

  std::vector<Row> rows;
  // 0: the plain series; 1: the tail (with the scene's ceiling) and fewer later rays; 2: the
  // same with the earlier tail rule, only settled series extrapolated (tailCeiling off).
  const std::string later = " + later-pass rays " + std::to_string(laterPassRays).substr(0, 4);
  for (int strategy = 0; strategy < 3; ++strategy)
    for (double eps : ladder) {
      RadiosityOptions ro = base;
      ro.autoEpsilon = eps;
      ro.bounceExtrapolation = strategy >= 1;
      ro.tailCeiling = strategy == 1;
      ro.laterPassRays = strategy >= 1 ? laterPassRays : 1.0;
      Row row;
      row.strategy = strategy == 0 ? "plain series" : strategy == 1 ? "tail" + later : "tail, settled series only" + later;
      row.epsilon = eps;
      std::vector<double> times;
      LightmapLighting l;
      std::vector<std::vector<glm::vec3>> e;
      for (int r = 0; r < runs; ++r) {
        double s = 0.0;
        e = irradiance(ro, &s, &l);
        times.push_back(s);
      }
      row.seconds = median(times);
      for (const std::string& note : l.notes) std::printf("  %s ε %g: %s\n", row.strategy.c_str(), eps, note.c_str());
      row.passes = l.passes.size();
      row.firstPasses = double(l.rays) / double(std::max<uint64_t>(1, l.passes.front().rays));
      double sum2 = 0.0, sumE = 0.0, sumRef = 0.0;
      size_t n = 0;
      for (size_t pg = 0; pg < texels.pages.size(); ++pg)
        for (size_t i = 0; i < texels.pages[pg].texels.size(); ++i) {
          if (!texels.pages[pg].texels[i].valid()) continue;
          const double want = glim::math::luma(ref[pg][i]), got = glim::math::luma(e[pg][i]);
          if (!(want > 0.0)) continue;
          const double rel = (got - want) / want;
          sum2 += rel * rel;
          row.maxRel = std::max(row.maxRel, std::abs(rel));
          sumE += got;
          sumRef += want;
          ++n;
        }
      row.rmsRel = std::sqrt(sum2 / double(std::max<size_t>(1, n)));
      row.meanErr = sumRef > 0.0 ? sumE / sumRef - 1.0 : 0.0;
      rows.push_back(row);
    }

  std::printf("| strategy | ε | passes | rays (first passes) | wall s (median) | RMS rel. err | max rel. err | mean err |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %g | %zu | %.2f | %.3f | %.2f %% | %.2f %% | %+.2f %% |\n", r.strategy.c_str(), r.epsilon, r.passes,
                r.firstPasses, r.seconds, 100.0 * r.rmsRel, 100.0 * r.maxRel, 100.0 * r.meanErr);
  double best[3] = {0.0, 0.0, 0.0};
  for (const Row& r : rows) {
    const int k = r.strategy == "plain series" ? 0 : r.strategy.rfind("tail, settled", 0) == 0 ? 2 : 1;
    if (r.rmsRel <= 0.01 && (best[k] == 0.0 || r.seconds < best[k])) best[k] = r.seconds;
  }
  std::printf("time to 1 %% (RMS relative error per texel): plain %.3f s, converging %.3f s, settled-only tail %.3f s",
              best[0], best[1], best[2]);
  if (best[0] > 0.0 && best[1] > 0.0) std::printf(": %.1fx faster\n", best[0] / best[1]);
  else std::printf(": a strategy never reached 1 %% on this ladder\n");
  return 0;
}
