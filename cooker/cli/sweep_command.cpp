// glimcook sweep SCENE --vary KNOB=V1,V2,... [--vary ...] --out DIR [--reference high|FILE]
//   [--reference-cube-res N] [--metric NAME] [bake options]
// Bakes every combination of the varied options, times each and measures its error against a
// reference bake (cooker/bake/sweep.h); writes DIR/sweep.csv, sweep.md and sweep.svg (error
// against seconds, log axes, the Pareto front drawn).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cooker/bake/sweep.h"
#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/plan/option_table.h"

namespace glim::cli {

namespace {

constexpr const char* kUsage =
    "usage: glimcook sweep SCENE.gltf|.glb --vary KNOB=V1,V2,... [--vary ...] --out DIR\n"
    "                      [--reference high|FILE] [--reference-cube-res N] [--metric NAME] [bake options]\n"
    "  --vary KNOB=V1,...     a bake option and its values (flags: on,off), or encoding=float,8bit; several\n"
    "                         --vary give every combination (at most 256)\n"
    "  --out DIR              sweep.csv, sweep.md, sweep.svg and the cached reference.bin\n"
    "  --reference high|FILE  high (default): bake a reference far above the high preset (cube-res N, every\n"
    "                         texel captured, bounces to 1e-5, DF by rays), cached in DIR by the scene's content\n"
    "                         and the options; FILE: a reference.bin of an earlier sweep\n"
    "  --reference-cube-res N the reference's capture resolution, default 128 (49,152 rays per texel)\n"
    "  --metric NAME          what the plot and the front use: rmse (default), max, shadow_edge, probe_rmse\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "glimcook sweep: %s\n%s", why.c_str(), kUsage);
  return 1;
}

}  // namespace

int runSweep(int argc, char** argv) {
  cook::SweepOptions so;
  std::vector<std::string> rest;
  if (Status st = cook::parseBakeArgs(argc, argv, 1, so.base, rest,
                                      {"--vary", "--out", "--reference", "--reference-cube-res", "--metric"},
                                      {"-h", "--help"});
      !st)
    return usage(st.message());
  std::string scenePath, metric = "rmse", reference = "high";
  for (size_t i = 0; i < rest.size(); ++i) {
    const std::string& a = rest[i];
    if (a == "--vary") {
      const std::string& v = rest[++i];
      const size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 >= v.size()) return usage("--vary needs KNOB=V1,V2,..., got '" + v + "'");
      cook::SweepKnob k;
      k.name = v.substr(0, eq);
      size_t start = eq + 1;
      while (true) {
        const size_t comma = v.find(',', start);
        k.values.push_back(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (k.values.back().empty()) return usage("--vary " + k.name + ": an empty value");
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      so.knobs.push_back(k);
    } else if (a == "--out") {
      so.outDir = rest[++i];
    } else if (a == "--reference") {
      reference = rest[++i];
    } else if (a == "--reference-cube-res") {
      char* end = nullptr;
      const std::string& v = rest[++i];
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 4 || n > 512)
        return usage("--reference-cube-res must be an integer in [4, 512], got '" + v + "'");
      so.referenceCubeRes = int(n);
    } else if (a == "--metric") {
      metric = rest[++i];
      if (metric != "rmse" && metric != "max" && metric != "shadow_edge" && metric != "probe_rmse")
        return usage("--metric must be rmse, max, shadow_edge or probe_rmse, got '" + metric + "'");
    } else if (a == "-h" || a == "--help") {
      std::printf("%s\nbake options (the base of every setting; knobs are their names):\n%s", kUsage,
                  cook::bakeOptionsHelp().c_str());
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (scenePath.empty()) {
      scenePath = a;
    } else {
      return usage("unexpected argument " + a);
    }
  }
  if (scenePath.empty()) return usage("no scene given");
  if (so.outDir.empty()) return usage("no output directory given (--out DIR)");
  if (so.knobs.empty()) return usage("nothing to vary (--vary KNOB=V1,V2,...)");
  if (reference != "high") so.referenceFile = reference;

  int exitCode = 0;
  auto scene = importForBake("sweep", scenePath, so.base, false, exitCode);
  if (!scene) return exitCode;
  auto key = cook::sceneContentKey(scenePath);
  if (!key) {
    std::fprintf(stderr, "glimcook sweep: %s\n", key.message().c_str());
    return 2;
  }
  so.sceneKey = *key;
  so.progress = [](const std::string& line) {
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  };
  auto result = cook::runSweep(*scene, so);
  if (!result) {
    std::fprintf(stderr, "glimcook sweep: %s\n", result.message().c_str());
    return result.message().rfind("--vary", 0) == 0 ? 1 : 2;
  }
  const std::string title = std::filesystem::path(scenePath).filename().string() + ": " + metric + " against bake time";
  if (Status st = cook::writeSweepOutputs(so.outDir, result->rows, metric, title); !st) {
    std::fprintf(stderr, "glimcook sweep: %s\n", st.message().c_str());
    return 2;
  }
  std::printf("%s", cook::sweepMarkdown(result->rows, metric).c_str());
  std::printf("sweep: %s/sweep.csv, %s/sweep.md, %s/sweep.svg\n", so.outDir.c_str(), so.outDir.c_str(), so.outDir.c_str());
  return 0;
}

}  // namespace glim::cli
