// The generator's entry point: builds a named sample level and writes its
// plain and Draco-compressed glTF files into a folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "platform/result.h"

namespace glim::sample {

// Names writeSample accepts.
std::vector<std::string> sampleNames();

// Writes DIR/NAME.gltf + NAME.bin and DIR/NAME-draco.gltf + NAME-draco.bin,
// creating DIR if needed. Returns the .gltf paths written.
Result<std::vector<std::filesystem::path>> writeSample(const std::string& name, const std::filesystem::path& dir);

}  // namespace glim::sample
