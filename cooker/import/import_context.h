// What every import stage shares: the parsed model, the scene being filled,
// and the file name that prefixes every message.
#pragma once

#include <string>
#include <utility>

#include <tiny_gltf.h>

#include "cooker/import/import.h"

namespace glim::cook::detail {

struct ImportContext {
  std::string file;       // name used in messages ("Duck.gltf")
  std::string baseDir;    // "" = external files are not allowed
  ImportOptions options;
  const tinygltf::Model* model = nullptr;
  Scene* scene = nullptr;

  // element: "accessor 3", "/nodes/2/extras/glim/light", ...
  Error error(const std::string& element, const std::string& what) const {
    return makeError(file + ": " + element + ": " + what);
  }
  // An error from a helper that already names the element ("/nodes/2/...: ...").
  Error prefixed(const Error& e) const { return makeError(file + ": " + e.message); }
  void warn(const std::string& element, const std::string& what) const {
    scene->warnings.push_back(file + ": " + element + ": " + what);
  }
};

}  // namespace glim::cook::detail
