// glimcook plan SCENE [--json] [--rays-per-second R] [bake options]
// Prints the bake plan (each effect on or off, and why; each instance lightmapped or
// probe-lit, and why) and its cost estimate, before anything is baked.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cooker/bake/estimate.h"
#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/plan/lightmap_policy.h"
#include "cooker/plan/option_table.h"

namespace glim::cli {

namespace {

constexpr const char* kUsage =
    "usage: glimcook plan SCENE.gltf|.glb [--json] [--rays-per-second R] [bake options]\n"
    "Prints what `glimcook bake` with the same options would do and what it would cost, without baking.\n"
    "  --json                the plan and estimate as JSON (stable: the same scene and options give the same\n"
    "                        bytes, but for the \"timing\" line)\n"
    "  --rays-per-second R   use R for the time estimate instead of measuring a sample of the scene's texels\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "glimcook plan: %s\n%s(glimcook plan --help lists the bake options)\n", why.c_str(), kUsage);
  return 1;
}

}  // namespace

int runPlan(int argc, char** argv) {
  cook::BakeOptions options;
  std::vector<std::string> rest;
  if (Status st = cook::parseBakeArgs(argc, argv, 1, options, rest, {"--rays-per-second"}, {"--json", "-h", "--help"}); !st)
    return usage(st.message());
  std::string scenePath;
  bool json = false;
  double raysPerSecond = 0.0;
  for (size_t i = 0; i < rest.size(); ++i) {
    const std::string& a = rest[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--rays-per-second") {
      char* end = nullptr;
      const std::string& v = rest[++i];
      raysPerSecond = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(raysPerSecond > 0.0) || raysPerSecond > 1e12)
        return usage("--rays-per-second must be a number in (0, 1e12], got '" + v + "'");
    } else if (a == "-h" || a == "--help") {
      std::printf("%s\nbake options:\n%s", kUsage, cook::bakeOptionsHelp().c_str());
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
  int exitCode = 0;
  auto scene = importForBake("plan", scenePath, options, false, exitCode);
  if (!scene) return exitCode;
  auto plan = cook::planBake(*scene, options);
  if (!plan) {
    std::fprintf(stderr, "glimcook plan: %s\n", plan.message().c_str());
    return 1;
  }
  auto estimate = cook::estimateBake(*scene, *plan, options.pack.target, raysPerSecond);
  if (!estimate) {
    std::fprintf(stderr, "glimcook plan: %s\n", estimate.message().c_str());
    return 2;
  }
  if (json) {
    std::string p = plan->json(2), e = estimate->json(4);
    // Nest the two objects one level down.
    std::string nested;
    for (char c : p.substr(0, p.size() - 1)) nested += c;  // without the closing brace
    while (!nested.empty() && (nested.back() == '\n' || nested.back() == ' ')) nested.pop_back();
    e.pop_back();
    std::printf("%s,\n  \"estimate\": %s  },\n  \"timing\": %s\n}\n", nested.c_str(), e.c_str(),
                estimate->timingJson().c_str());
    return 0;
  }
  std::printf("%s: plan (quality %s, target %s)\n", scenePath.c_str(), cook::qualityName(plan->settings.quality),
              format::targetName(options.pack.target));
  if (scene->lightmapDensity) std::printf("  lightmap %s\n", cook::describeDensity(*scene->lightmapDensity).c_str());
  for (const std::string& l : plan->lines()) std::printf("  %s\n", l.c_str());
  std::printf("instances:\n");
  for (const cook::InstancePlan& ip : plan->instances)
    std::printf("  %s: %s - %s\n", ip.name.c_str(), ip.lightmapped ? "lightmap" : "probes", ip.reason.c_str());
  std::printf("estimate:\n");
  for (const std::string& l : estimate->lines()) std::printf("  %s\n", l.c_str());
  return 0;
}

}  // namespace glim::cli
