// Test helpers: run glim-make-sample into a temporary folder, load what it
// wrote with tinygltf, and read accessors back as plain vectors.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace glim::sample::test {

// A fresh folder under the system temp dir, removed when the process ends.
std::filesystem::path makeTempDir(const std::string& tag);

// Runs the generator binary with `args` (already shell-quoted); returns its
// exit code, or -1 if it did not exit normally. stderr goes to `stderrPath` if given.
int runGenerator(const std::string& args, const std::filesystem::path& stderrPath = {});

std::string shellQuote(const std::string& s);

struct GeneratedCourtyard {
  std::filesystem::path dir;
  tinygltf::Model plain;
  tinygltf::Model draco;
  std::string error;  // non-empty when generation or loading failed
};

// Generated once per test process.
const GeneratedCourtyard& generatedCourtyard();

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int accessor);
std::vector<glm::vec2> readVec2(const tinygltf::Model& model, int accessor);
std::vector<uint32_t> readIndices(const tinygltf::Model& model, int accessor);

// Node -> world transforms, following the default scene's hierarchy.
std::vector<glm::mat4> worldTransforms(const tinygltf::Model& model);

// extras.glim of a value (node, material, scene), or a null Value.
const tinygltf::Value& glimExtras(const tinygltf::Value& extras);

// The node's own extras.glim.dynamic.
bool isDynamic(const tinygltf::Node& node);
// Per node of the default scene: dynamic by its own flag or a dynamic ancestor's
// (the importer's rule: a dynamic node's children move with it).
std::vector<bool> dynamicNodes(const tinygltf::Model& model);

}  // namespace glim::sample::test
