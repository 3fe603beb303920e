// glimcook bake SCENE -o LEVEL.glim [bake options]   (options: cooker/plan/option_table.cpp)
// glimcook bake SCENE --target ios,mac,pc -o OUTDIR   (the lighting baked once, packed per target)
// Imports, plans, bakes (atlas, texels, radiosity, static shadow, probes, encoding) and writes
// the level(s).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>

#include "cooker/bake/bake_level.h"
#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/pack/target_profile.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/plan/option_table.h"
#include "cooker/pack/write_level_file.h"

namespace glim::cli {

namespace {

constexpr const char* kUsage =
    "usage: glimcook bake SCENE.gltf|.glb -o LEVEL.glim [bake options]\n"
    "       glimcook bake SCENE.gltf|.glb --target ios,mac,pc -o OUTDIR [bake options]\n"
    "Plans, bakes and packs the level (docs/bake.md); prints the plan, then what each stage did.\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "glimcook bake: %s\n%s(glimcook bake --help lists the options)\n", why.c_str(), kUsage);
  return 1;
}

// A bar on a terminal, a plain line every few seconds otherwise.
class Progress {
 public:
  Progress() : tty_(isatty(2) != 0) {}
  void operator()(const std::string& stage, double f) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto now = std::chrono::steady_clock::now();
    if (tty_) {
      if (stage == stage_ && now - last_ < std::chrono::milliseconds(100) && f < 1.0) return;
      int filled = int(std::lround(f * 30.0));
      std::fprintf(stderr, "\r%-8s [%s%s] %5.1f%%", stage.c_str(), std::string(size_t(filled), '#').c_str(),
                   std::string(size_t(30 - filled), '.').c_str(), f * 100.0);
      if (f >= 1.0) std::fprintf(stderr, "\n");
    } else {
      if (stage == stage_ && now - last_ < std::chrono::seconds(5)) return;
      std::fprintf(stderr, "%s: %.0f%%\n", stage.c_str(), f * 100.0);
    }
    std::fflush(stderr);
    stage_ = stage;
    last_ = now;
  }

 private:
  bool tty_;
  std::mutex mutex_;
  std::string stage_;
  std::chrono::steady_clock::time_point last_{};
};


}  // namespace

void printBakeReport(const std::string& outPath, const format::Level& level, const cook::BakeReport& report,
                     const cook::BakeOptions& options) {
  std::printf("%s: target %s%s\n", outPath.c_str(), format::targetName(level.target),
              report.sharedLighting ? " (lighting shared with an earlier target: same atlas)" : "");
  std::printf("  lightmap: %d page(s) of %d², occupancy %.1f%%, %s\n", report.pages, report.pageSize,
              report.occupancy * 100.0, report.sampler.empty() ? "not captured" : report.sampler.c_str());
  std::printf("  texels: %zu (valid %zu, of which %zu conservative border texels; %zu invalid)\n", report.texels,
              report.validTexels, report.conservativeTexels, report.invalidTexels);
  for (const auto& p : report.passes) {
    std::printf("  pass %d: %.2f s, %llu rays, %zu points captured, %zu texels interpolated, adds %.3g%% of the accumulated energy\n",
                p.pass, p.seconds, static_cast<unsigned long long>(p.rays), p.captured, p.interpolated,
                p.relativeGain * 100.0);
    if (p.earlyStops) std::printf("    adaptive rays: %zu of the captured points stopped after the first quarter\n", p.earlyStops);
  }
  std::printf("  static shadow: %s, %zu texels near an edge\n",
              (level.meta.bakedEffects & format::kBakedStaticShadow) ? "distance field baked" : "not baked",
              report.shadowEdgeTexels);
  if (const cook::SeamReport& sr = report.seams; sr.stitched)
    std::printf("  seams: %zu edges in %zu instances (%zu on hard edges left alone), %zu pairs (%zu reading texels "
                "without lighting), %zu texels stitched (largest change %.3g of the range), %zu code moves; decoded gap "
                "max %.3g -> %.3g, mean %.3g -> %.3g of the range (%zu -> %zu pairs above 1/255; at 45° normals max "
                "%.3g -> %.3g); %.2f s\n",
                sr.edges, sr.instances, sr.creases, sr.pairs, sr.skippedPairs, sr.texels, sr.maxTexelChange, sr.codeMoves,
                sr.before.max, sr.after.max, sr.before.mean, sr.after.mean, sr.before.visible, sr.after.visible,
                sr.before.maxTilted, sr.after.maxTilted, sr.seconds);
  std::printf("  probes: %zu (%zu invalid, %zu pushed out of geometry) in %zu grid(s)\n", report.probes,
              report.invalidProbes, report.movedProbes, level.probeGrids.size());
  std::printf("  luma range %.4g, clipped texels %zu (L0) %zu (L1)\n", double(report.maxLuma), report.clippedL0,
              report.clippedL1);
  for (const auto& n : report.notes) std::printf("  note: %s\n", n.c_str());
  const cook::BakeWork& w = report.work;
  std::printf("  work: %llu lightmap texels, %llu emissive-pass rays, %llu bounce rays, %llu light samples, "
              "%llu shadow-map texels, %llu distance-field texels, %llu probes (%llu rays), %llu skin records, "
              "%llu environment texels\n",
              (unsigned long long)w.lightmapTexels, (unsigned long long)w.emissiveRays, (unsigned long long)w.bounceRays,
              (unsigned long long)w.lightSamples, (unsigned long long)w.shadowMapTexels,
              (unsigned long long)w.distanceFieldTexels, (unsigned long long)w.probes, (unsigned long long)w.probeRays,
              (unsigned long long)w.skinRecords, (unsigned long long)w.environmentTexels);
  std::printf("  time:");
  for (const auto& s : report.stages) std::printf(" %s %.2f s;", s.name.c_str(), s.seconds);
  double radiositySeconds = 0.0;
  for (const auto& s : report.stages)
    if (s.name == "radiosity" || s.name == "probes") radiositySeconds += s.seconds;
  std::printf(" total %.2f s\n  rays: %llu, %.2f Mrays/s\n", report.seconds, static_cast<unsigned long long>(report.rays),
              radiositySeconds > 0 ? double(report.rays) / radiositySeconds * 1e-6 : 0.0);
  if (!options.dumpDir.empty()) std::printf("  dump: %s\n", options.dumpDir.c_str());
}

Status bakeOutputs(const std::string& scenePath, const std::string& outPath, const cook::BakeOptions& options,
                   std::vector<std::string>& outputs) {
  std::vector<format::Target> targets = options.targets;
  if (targets.empty()) targets.push_back(options.pack.target);
  outputs.clear();
  if (targets.size() == 1) {
    outputs.push_back(outPath);
    return {};
  }
  std::error_code ec;
  std::filesystem::create_directories(outPath, ec);
  if (ec) return makeError(outPath + ": cannot create the output directory: " + ec.message());
  const std::string stem = std::filesystem::path(scenePath).stem().string();
  for (format::Target t : targets)
    outputs.push_back((std::filesystem::path(outPath) / (stem + "-" + format::targetName(t) + ".glim")).string());
  return {};
}

std::vector<std::string> manifestArgs(int argc, char** argv, int first) {
  std::vector<std::string> args;
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-o" || a == "--output") {
      ++i;
      continue;
    }
    const cook::BakeOptionSpec* spec = a.size() > 2 && a[0] == '-' && a[1] == '-' ? cook::findBakeOption(a) : nullptr;
    if (!spec) continue;  // the scene
    const bool value = spec->type != cook::OptionType::Flag;
    const std::string name(spec->name);
    if (name == "work-dir" || name == "shards" || name == "resume" || name == "threads") {
      i += value ? 1 : 0;
      continue;
    }
    args.push_back(a);
    if (value && i + 1 < argc) args.push_back(argv[++i]);
  }
  return args;
}

int runBake(int argc, char** argv) {
  std::string scenePath, outPath;
  cook::BakeOptions options;
  std::vector<std::string> rest;
  if (Status st = cook::parseBakeArgs(argc, argv, 1, options, rest, {"-o", "--output"}, {"-h", "--help"}); !st)
    return usage(st.message());
  for (size_t i = 0; i < rest.size(); ++i) {
    const std::string& a = rest[i];
    if (a == "-o" || a == "--output") {
      outPath = rest[++i];
    } else if (a == "-h" || a == "--help") {
      std::printf("%s\noptions:\n%s", kUsage, cook::bakeOptionsHelp().c_str());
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
  if (outPath.empty()) return usage("no output given (-o LEVEL.glim)");
  std::vector<format::Target> targets = options.targets;
  if (targets.empty()) targets.push_back(options.pack.target);
  if (options.workDir.empty() && (options.shards > 0 || options.resume))
    return usage(std::string(options.resume ? "--resume" : "--shards") + " needs --work-dir DIR");
  if (!options.workDir.empty()) {
    std::vector<std::string> outputs;
    if (Status st = bakeOutputs(scenePath, outPath, options, outputs); !st) {
      std::fprintf(stderr, "glimcook bake: %s\n", st.message().c_str());
      return 2;
    }
    return runDistributedBake(scenePath, outputs, manifestArgs(argc, argv, 1), options);
  }

  int exitCode = 0;
  auto scene = importForBake("bake", scenePath, options, true, exitCode);
  if (!scene) return exitCode;
  auto plan = cook::planBake(*scene, options);
  if (!plan) {
    std::fprintf(stderr, "glimcook bake: %s\n", plan.message().c_str());
    return 1;
  }
  std::printf("plan:\n");
  for (const std::string& l : plan->lines()) std::printf("  %s\n", l.c_str());
  std::fflush(stdout);

  std::vector<std::string> outputs;
  if (Status st = bakeOutputs(scenePath, outPath, options, outputs); !st) {
    std::fprintf(stderr, "glimcook bake: %s\n", st.message().c_str());
    return 2;
  }

  Progress progress;
  options.progress = [&](const std::string& stage, double f) { progress(stage, f); };
  std::vector<cook::BakeReport> reports;
  auto levels = cook::bakeLevels(*scene, options, targets, reports);
  if (!levels) {
    std::fprintf(stderr, "glimcook bake: %s\n", levels.message().c_str());
    return 2;
  }
  for (size_t t = 0; t < targets.size(); ++t) {
    if (auto st = pack::writeLevelFile((*levels)[t], outputs[t]); !st) {
      std::fprintf(stderr, "glimcook bake: %s\n", st.message().c_str());
      return 2;
    }
  }
  for (size_t t = 0; t < targets.size(); ++t) {
    const format::Level& level = (*levels)[t];
    for (const auto& w : reports[t].warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const auto& [k, v] : level.meta.entries)
      if (k == "warning") std::fprintf(stderr, "warning: %s\n", v.c_str());
    printBakeReport(outputs[t], level, reports[t], options);
  }
  return 0;
}

}  // namespace glim::cli
