// The seam stitch (docs/bake.md "Seams") on FlightHelmet (../shared/assets/khronos, auto-
// unwrapped): the decoded gap between the two sides of every seam sample pair (gap / range,
// cooker/seams/seam_discontinuity.h) at the pair's normal and at normals tilted 45° from it,
// as baked, after the float SH stitch alone, after the code step channel by channel, with the
// decoded moves at the pair's normal alone, and as the bake does it — with each step's time.
//
// build/bin/bench_seams [--texels-per-meter X] [--quality draft|default|high] [--threads T]
//                       [--lambda L] [--tilt-weight W] [--decoded-sweeps N] [--no-check]
//
// The lighting is baked once with the stitch off; the stitch's steps then run on it as
// bakeLevel runs them (same functions, same luma range). Unless --no-check, a second bake
// with the stitch on must give the same lightmap bytes as those steps.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cooker/bake/bake_level.h"
#include "cooker/encode/encode_lightmap.h"
#include "cooker/import/import.h"
#include "cooker/plan/light_overrides.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/seams/seam_discontinuity.h"
#include "cooker/seams/seam_samples.h"
#include "cooker/seams/seam_stitch.h"

namespace {

using namespace glim;
using namespace glim::cook;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::vector<format::LightmapPage> pagesOf(const EncodedLightmap& e) {
  std::vector<format::LightmapPage> out;
  for (const EncodedLightmapPage& p : e.pages) {
    format::LightmapPage page;
    page.width = page.height = uint32_t(p.size);
    page.image0 = p.image0;
    page.image1 = p.image1;
    out.push_back(std::move(page));
  }
  return out;
}

void row(const char* what, const SeamDiscontinuity& d, double seconds) {
  std::printf("| %-44s | %8.5f | %8.6f | %6zu (%.2f %%) | %8.5f | %8.3f |\n", what, d.max, d.mean, d.visible,
              d.pairs ? 100.0 * double(d.visible) / double(d.pairs) : 0.0, d.maxTilted, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  BakeOptions options;
  options.quality = BakeQuality::Draft;
  options.texelsPerMeter = 128.0f;
  options.pack.target = format::Target::Pc;
  SeamStitchOptions so;
  bool check = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--texels-per-meter" && i + 1 < argc) options.texelsPerMeter = float(std::atof(argv[++i]));
    else if (a == "--threads" && i + 1 < argc) options.threads = std::atoi(argv[++i]);
    else if (a == "--lambda" && i + 1 < argc) so.lambda = std::atof(argv[++i]);
    else if (a == "--tilt-weight" && i + 1 < argc) so.tiltWeight = std::atof(argv[++i]);
    else if (a == "--decoded-sweeps" && i + 1 < argc) so.decodedSweeps = std::atoi(argv[++i]);
    else if (a == "--no-check") check = false;
    else if (a == "--quality" && i + 1 < argc) {
      const std::string q = argv[++i];
      options.quality = q == "high" ? BakeQuality::High : q == "default" ? BakeQuality::Default : BakeQuality::Draft;
    } else {
      std::fprintf(stderr, "usage: bench_seams [--texels-per-meter X] [--quality draft|default|high] [--threads T] "
                           "[--lambda L] [--tilt-weight W] [--decoded-sweeps N] [--no-check]\n");
      return 2;
    }
  }
  const std::string path = std::string(GLIM_SHARED_DIR) + "/assets/khronos/FlightHelmet/glTF/FlightHelmet.gltf";
  if (!std::filesystem::exists(path)) {
    std::fprintf(stderr, "bench_seams: %s not found\n", path.c_str());
    return 1;
  }
  auto scene = importScene(path);
  if (!scene) {
    std::fprintf(stderr, "bench_seams: %s\n", scene.message().c_str());
    return 1;
  }
  std::vector<std::string> warnings;
  if (Status st = applyLightOverrides(*scene, options, warnings); !st) {
    std::fprintf(stderr, "bench_seams: %s\n", st.message().c_str());
    return 1;
  }
  auto prepared = prepareLightmaps(*scene, options);
  if (!prepared) {
    std::fprintf(stderr, "bench_seams: %s\n", prepared.message().c_str());
    return 1;
  }

  BakeOptions off = options;
  off.seamStitch = false;
  BakeReport report;
  BakeDetail detail;
  auto t0 = Clock::now();
  auto level = bakeLevel(*scene, off, report, &detail);
  if (!level) {
    std::fprintf(stderr, "bench_seams: %s\n", level.message().c_str());
    return 1;
  }
  const double bakeSeconds = since(t0);

  t0 = Clock::now();
  const SeamSamples seams = sampleSeams(*scene, detail.atlas);
  const double sampleSeconds = since(t0);
  LightmapLighting lighting = detail.lighting;
  const TexelSet& texels = detail.texels;
  LumaRangeOptions range;
  range.fixed = lightmapLumaRange(lighting, texels);
  const EncodedLightmap baked = encodeLightmap(lighting, texels, {}, range);
  const glm::vec3 irradianceRange = decodedIrradianceRange(pagesOf(baked), range.fixed, texels);

  t0 = Clock::now();
  const SeamSystems systems = buildSeamSystems(seams, lighting.valid, so);
  const double buildSeconds = since(t0);
  t0 = Clock::now();
  stitchLightmapSeams(lighting, systems);
  const double floatSeconds = since(t0);
  EncodedLightmap stitched = encodeLightmap(lighting, texels, {}, range);
  const SeamDiscontinuity floatGap =
      measureSeamDiscontinuity(seams, pagesOf(stitched), range.fixed, irradianceRange, lighting.valid);
  // The encoded step's parts: the channels alone (no decoded moves), and the decoded moves
  // measured at the pair's normal alone (tilt weight 0).
  auto variant = [&](const char* what, int decodedSweeps, double tiltWeight) {
    SeamStitchOptions vo = so;
    vo.decodedSweeps = decodedSweeps;
    vo.tiltWeight = tiltWeight;
    EncodedLightmap copy = stitched;
    const auto tv = Clock::now();
    stitchEncodedSeams(copy, systems, irradianceRange, vo);
    const double seconds = since(tv);
    row(what, measureSeamDiscontinuity(seams, pagesOf(copy), range.fixed, irradianceRange, lighting.valid),
        floatSeconds + seconds);
  };
  t0 = Clock::now();
  const EncodedStitchStats codeStats = stitchEncodedSeams(stitched, systems, irradianceRange, so);
  const double codeSeconds = since(t0);

  size_t valid = 0;
  for (const TexelPage& p : texels.pages)
    for (const LightmapTexel& t : p.texels) valid += t.valid();
  std::printf("FlightHelmet, %g texels/m, %s, lambda %g: %d page(s) of %d², %zu valid texels, bake %.1f s (stitch off)\n",
              double(options.texelsPerMeter), qualityName(options.quality), so.lambda, detail.atlas.pageCount,
              detail.atlas.pageSize, valid, bakeSeconds);
  std::printf("seams: %zu edges in %zu instances, %zu on hard edges left alone; %zu pairs (%zu read texels without "
              "lighting); %zu texels free to move; %zu code moves; sampling %.3f s\n\n",
              seams.edges, seams.instances, seams.creases, systems.pairs, systems.skippedPairs, systems.texels,
              codeStats.codeMoves + codeStats.decodedMoves, sampleSeconds);
  std::printf("least-squares systems built and factorised in %.3f s\n", buildSeconds);
  std::printf("| decoded seam gap / range                     |      max |     mean | pairs > 1/255   | max, tilted | time (s) |\n");
  std::printf("|----------------------------------------------|----------|----------|-----------------|-------------|----------|\n");
  row("as baked (--seam-stitch off)", measureSeamDiscontinuity(seams, pagesOf(baked), range.fixed, irradianceRange, lighting.valid), 0.0);
  row("float SH stitch alone", floatGap, floatSeconds);
  variant("float + codes, channel by channel", 0, so.tiltWeight);
  variant("float + codes + decoded, pair normal only", so.decodedSweeps, 0.0);
  row("float + codes + decoded (the bake)", measureSeamDiscontinuity(seams, pagesOf(stitched), range.fixed, irradianceRange, lighting.valid),
      floatSeconds + codeSeconds);
  std::printf("(times: the steps after the systems are built; %zu pairs measured)\n",
              measureSeamDiscontinuity(seams, pagesOf(baked), range.fixed, irradianceRange, lighting.valid).pairs);
  std::printf("\ncode gaps (any channel) before / after the encoded stitch: %.3f / %.3f codes\n", codeStats.maxCodeGapBefore,
              codeStats.maxCodeGapAfter);

  if (check) {
    BakeReport onReport;
    auto on = bakeLevel(*scene, options, onReport);
    if (!on) {
      std::fprintf(stderr, "bench_seams: %s\n", on.message().c_str());
      return 1;
    }
    const std::vector<format::LightmapPage> mine = pagesOf(stitched);
    const bool same = on->lightmapPages == mine;
    double stitchStage = 0.0;
    for (const BakeStage& s : onReport.stages)
      if (s.name == "seam stitch") stitchStage += s.seconds;
    std::printf("check: the stitch-on bake's lightmap pages are %s these steps'; its seam stitch stage %.3f s, "
                "its measure max %.5f mean %.6f\n",
                same ? "identical to" : "DIFFERENT from", stitchStage, onReport.seams.after.max, onReport.seams.after.mean);
    if (!same) return 1;
  }
  return 0;
}
