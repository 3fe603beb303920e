// glim's own conventions, read from glTF `extras.glim` objects (the names and
// shapes are documented in docs/gltf-conventions.md). Errors name the JSON
// pointer of the offending value; the caller prefixes the file.
#pragma once

#include <optional>
#include <string>

#include "cooker/import/import_context.h"

namespace glim::cook::detail {

// scenes[i].extras.glim: sky, texelsPerMeter, probes -> Scene.
Status readSceneExtras(const tinygltf::Value& extras, const std::string& pointer, const ImportContext& ctx);

struct NodeExtras {
  bool dynamic = false;
  std::optional<bool> lightmap;
  std::optional<float> texelsPerMeter;  // this node's (and its descendants') lightmap density
  std::optional<ShapeLight> light;  // transform and node left for the caller
};
Result<NodeExtras> readNodeExtras(const tinygltf::Value& extras, const std::string& pointer, const ImportContext& ctx);

// meshes[i].extras.glim: unwrap, lightmap -> Mesh.
Status readMeshExtras(const tinygltf::Value& extras, const std::string& pointer, const ImportContext& ctx, Mesh& mesh);

// materials[i].extras.glim.skin -> SkinParams.
Result<std::optional<SkinParams>> readMaterialExtras(const tinygltf::Value& extras, const std::string& pointer,
                                                     const ImportContext& ctx);

}  // namespace glim::cook::detail
