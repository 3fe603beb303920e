// Writes a tinygltf::Model as a .gltf plus its .bin (the buffer's uri) so that
// nothing half-written is ever left under the final names: both files are
// written into a private staging folder beside them, then renamed into place.
#pragma once

#include <filesystem>

#include <tiny_gltf.h>

#include "platform/result.h"

namespace glim::sample {

Status writeGltfFiles(const tinygltf::Model& model, const std::filesystem::path& gltfPath);

}  // namespace glim::sample
