// Mesh primitives: attributes from accessors or Draco, topology converted to
// a triangle list, then checked (finite positions, indices in range) and
// cleaned (degenerate triangles dropped and counted).
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "cooker/import/gltf_source.h"
#include "cooker/import/import_context.h"

namespace glim::cook::detail {

// Vertex streams as read, before topology conversion and checks.
struct VertexStreams {
  std::vector<float> positions, normals, tangents, uv0, uv1;  // 3, 3, 4, 2, 2 floats per vertex
  std::vector<uint32_t> indices;
  bool indexed = false;
};

// Fills Scene::meshes (one per glTF mesh, same order) from every mesh in the model.
Status importMeshes(const ImportContext& ctx, const std::map<std::pair<int, int>, DracoExtension>& draco);

// Triangle list from a primitive's mode; false for points/lines (skipped).
// Throws nothing; unknown modes are reported by the caller.
bool toTriangleList(int mode, const std::vector<uint32_t>& in, std::vector<uint32_t>& out);

}  // namespace glim::cook::detail
