#include <cstdio>

#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/plan/light_overrides.h"

namespace glim::cli {

std::optional<cook::Scene> importForBake(const char* command, const std::string& path, const cook::BakeOptions& options) {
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
  return std::move(*scene);
}

}  // namespace glim::cli
