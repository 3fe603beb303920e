#include <cstdio>

#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/plan/light_overrides.h"
#include "cooker/plan/lightmap_policy.h"

namespace glim::cli {

std::optional<cook::Scene> importForBake(const char* command, const std::string& path, const cook::BakeOptions& options,
                                         bool printUnwrap, int& exitCode) {
  exitCode = 2;
  auto scene = cook::importScene(path);
  if (!scene) {
    std::fprintf(stderr, "glimcook %s: %s\n", command, scene.message().c_str());
    return std::nullopt;
  }
  for (const auto& w : scene->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::vector<std::string> warnings;
  if (Status st = cook::applyLightOverrides(*scene, options, warnings); !st) {
    std::fprintf(stderr, "glimcook %s: %s\n", command, st.message().c_str());
    return std::nullopt;
  }
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  // Lightmap or probes, and generated UVs, decided once (for a sweep: at the base density).
  auto prepared = cook::prepareLightmaps(*scene, options);
  if (!prepared) {
    std::fprintf(stderr, "glimcook %s: %s\n", command, prepared.message().c_str());
    exitCode = 1;
    return std::nullopt;
  }
  for (const auto& w : prepared->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (printUnwrap) {
    std::printf("lightmap %s\n", cook::describeDensity(prepared->density).c_str());
    for (const auto& u : prepared->unwrapped)
      std::printf("unwrap: mesh %d '%s' (%s): %d charts, %d×%d texels, L2 stretch %.3f, %.2f s\n", u.mesh,
                  scene->meshes[size_t(u.mesh)].name.c_str(), u.why.c_str(), u.stats.charts, u.stats.width,
                  u.stats.height, u.stats.l2Stretch, u.stats.seconds);
  }
  exitCode = 0;
  return std::move(*scene);
}

}  // namespace glim::cli
