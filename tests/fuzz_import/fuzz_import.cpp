// libFuzzer entry point over the importer: any bytes, as .gltf JSON or .glb,
// must give a Scene or an error, never a crash. External files are refused
// (baseDir ""), so only data: URIs and GLB chunks are reachable.
#include <cstddef>
#include <cstdint>

#include "cooker/import/import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  glim::cook::ImportOptions opts;
  opts.loadImages = (size % 2) == 0;  // exercise both paths without doubling the work per input
  auto scene = glim::cook::importSceneFromMemory(data, size, "fuzz.gltf", "", opts);
  if (scene) {
    // Touch what was built so a bad index would show under the sanitizers.
    size_t n = 0;
    for (const auto& inst : scene->instances) n += scene->meshes.at(size_t(inst.mesh)).primitives.size();
    for (const auto& m : scene->meshes)
      for (const auto& p : m.primitives)
        for (uint32_t i : p.indices) n += p.positions.at(i).x > 0 ? 1 : 0;
    (void)n;
  }
  return 0;
}
