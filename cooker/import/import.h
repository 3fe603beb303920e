// glTF 2.0 (.gltf / .glb) -> cook::Scene. Every failure on input is a Result
// error naming the file and the element; nothing here crashes on bad input.
// What maps onto what is documented in docs/gltf-conventions.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct ImportOptions {
  bool loadImages = true;  // decode textures to RGBA8 and read the sky image
};

Result<Scene> importScene(const std::string& path, const ImportOptions& opts = {});

// Same from bytes (.gltf JSON or .glb), for the fuzzer; baseDir resolves
// external URIs ("" = none allowed).
Result<Scene> importSceneFromMemory(const uint8_t* data, size_t size, const std::string& nameForMessages,
                                    const std::string& baseDir, const ImportOptions& opts = {});

}  // namespace glim::cook
