// MeshData: one indexed triangle mesh as the sample generator builds it, in
// metres and object space, before it is encoded as a glTF primitive.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace glim::sample {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uv0;  // TEXCOORD_0: material UVs
  std::vector<glm::vec2> uv1;  // TEXCOORD_1: lightmap UVs in [0,1]^2; empty for dynamic objects
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from outside

  bool hasLightmapUV() const { return !uv1.empty(); }
  size_t vertexCount() const { return positions.size(); }
  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace glim::sample
