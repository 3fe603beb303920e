// First look at the raw bytes, before tinygltf: split a .glb into its chunks,
// check what tinygltf trusts blindly (GLB chunk sizes, buffer and bufferView
// ranges, external files, required extensions), and take the
// KHR_draco_mesh_compression objects out of the JSON so that glim decodes
// Draco itself, with its own checks, instead of tinygltf's unchecked path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "platform/result.h"

namespace glim::cook::detail {

// One primitive's KHR_draco_mesh_compression object.
struct DracoExtension {
  int bufferView = -1;
  std::map<std::string, int> attributes;  // glTF semantic -> Draco unique attribute id
  int indices = -1;  // the primitive's "indices" accessor (removed from the JSON tinygltf sees)
};

struct GltfSource {
  bool binary = false;
  std::string json;           // the JSON tinygltf parses (rewritten when Draco was taken out)
  std::vector<uint8_t> bin;   // GLB BIN chunk payload
  std::map<std::pair<int, int>, DracoExtension> draco;  // (mesh, primitive) -> extension
  std::vector<std::string> extensionsUsed;
};

// The glTF extensions glim honours; a required extension outside this list is an error.
bool isSupportedExtension(const std::string& name);

Result<GltfSource> readGltfSource(const uint8_t* data, size_t size, const std::string& file,
                                  const std::string& baseDir);

// A .glb holding `json` and `bin`, laid out the way tinygltf expects.
std::vector<uint8_t> makeGlb(const std::string& json, const std::vector<uint8_t>& bin);

// Percent-decoding of a relative URI ("my%20file.bin" -> "my file.bin").
std::string decodeUri(const std::string& uri);

}  // namespace glim::cook::detail
