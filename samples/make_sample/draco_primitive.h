// Encodes one generated mesh as a KHR_draco_mesh_compression payload with
// Draco's own encoder (edgebreaker connectivity, quantised attributes), then
// decodes it back: the glTF accessors must describe the decoded data (its
// point count, its POSITION min/max), and decoding proves the payload is sound.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "platform/result.h"
#include "samples/make_sample/mesh_data.h"

namespace glim::sample {

// Quantisation bits per attribute. Step = (largest extent of the attribute's
// bounding box) / (2^bits - 1); normals are octahedral, 2 / (2^bits - 1) per axis.
inline constexpr int kDracoPositionBits = 14;
inline constexpr int kDracoNormalBits = 10;
inline constexpr int kDracoTexCoordBits = 12;

struct DracoPrimitive {
  std::vector<uint8_t> bytes;  // the compressed bufferView contents
  // Draco unique attribute ids, as the extension's "attributes" lists them; -1 = absent.
  int positionId = -1;
  int normalId = -1;
  int uv0Id = -1;
  int uv1Id = -1;
  size_t pointCount = 0;     // vertices after decoding (the accessors' count)
  size_t triangleCount = 0;
  glm::vec3 positionMin{0.0f};  // of the decoded positions
  glm::vec3 positionMax{0.0f};
};

// `label` names the mesh in error messages.
Result<DracoPrimitive> encodeDracoPrimitive(const MeshData& mesh, const std::string& label);

}  // namespace glim::sample
