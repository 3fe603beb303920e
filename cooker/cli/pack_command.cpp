// glimcook pack SCENE -o LEVEL.glim [--target ios|mac|pc]
// Imports a glTF scene and cooks its geometry, materials, textures, instances,
// cameras and sun into a .glim level for one target (no baked lighting yet).
#include <cstdio>
#include <cstring>
#include <string>

#include "cooker/cli/commands.h"
#include "cooker/import/import.h"
#include "cooker/pack/pack_scene.h"
#include "cooker/pack/target_profile.h"
#include "cooker/pack/write_level_file.h"

namespace glim::cli {

namespace {

int usage(const char* why) {
  std::fprintf(stderr, "glimcook pack: %s\nusage: glimcook pack SCENE.gltf|.glb -o LEVEL.glim [--target ios|mac|pc]\n", why);
  return 1;
}

}  // namespace

int runPack(int argc, char** argv) {
  std::string scenePath, outPath;
  pack::PackOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "-o" || a == "--output") && i + 1 < argc) {
      outPath = argv[++i];
    } else if (a == "--target" && i + 1 < argc) {
      const auto t = pack::parseTarget(argv[++i]);
      if (!t) return usage((std::string("unknown target '") + argv[i] + "' (ios, mac or pc)").c_str());
      options.target = *t;
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: glimcook pack SCENE.gltf|.glb -o LEVEL.glim [--target ios|mac|pc]\n");
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (scenePath.empty()) {
      scenePath = a;
    } else {
      return usage(("unexpected argument " + a).c_str());
    }
  }
  if (scenePath.empty()) return usage("no scene given");
  if (outPath.empty()) return usage("no output given (-o LEVEL.glim)");

  auto scene = cook::importScene(scenePath);
  if (!scene) {
    std::fprintf(stderr, "glimcook pack: %s\n", scene.message().c_str());
    return 2;
  }
  auto level = pack::packScene(*scene, options);
  if (!level) {
    std::fprintf(stderr, "glimcook pack: %s\n", level.message().c_str());
    return 2;
  }
  if (auto st = pack::writeLevelFile(*level, outPath); !st) {
    std::fprintf(stderr, "glimcook pack: %s\n", st.message().c_str());
    return 2;
  }
  size_t primitives = 0, vertices = 0;
  for (const auto& m : level->meshes) {
    primitives += m.primitives.size();
    for (const auto& p : m.primitives) vertices += p.vertexCount;
  }
  std::printf("%s: target %s, %zu meshes (%zu primitives, %zu vertices), %zu materials, %zu textures, "
              "%zu instances, %zu cameras%s; lighting not baked\n",
              outPath.c_str(), format::targetName(level->target), level->meshes.size(), primitives, vertices,
              level->materials.size(), level->textures.size(), level->instances.size(), level->cameras.size(),
              level->hasStaticShadow ? ", sun" : "");
  for (const auto& w : scene->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const auto& [k, v] : level->meta.entries) {
    if (k == "warning") std::fprintf(stderr, "warning: %s\n", v.c_str());
  }
  return 0;
}

}  // namespace glim::cli
