// Axis-aligned box meshes centred on the origin, flat shaded (four vertices per
// face), one lightmap chart per face. Walls, columns, the roof, the ground
// (a box of zero height with only its top face) and crates are all boxes.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "samples/make_sample/lightmap_uv.h"
#include "samples/make_sample/mesh_data.h"

namespace glim::sample {

// Which faces to emit: faces hidden against the ground or a wall are left out
// so they take no lightmap space.
enum BoxFace : uint8_t {
  kFacePosX = 1 << 0,
  kFaceNegX = 1 << 1,
  kFacePosY = 1 << 2,
  kFaceNegY = 1 << 3,
  kFacePosZ = 1 << 4,
  kFaceNegZ = 1 << 5,
};
using BoxFaces = uint8_t;
inline constexpr BoxFaces kAllFaces = 0x3f;
inline constexpr BoxFaces kNoBottom = kAllFaces & ~kFaceNegY;

// size: full extents in metres. Faces of zero area are skipped whatever the mask.
// TEXCOORD_0 is in metres along each face (tiling material UVs).
MeshData buildBoxMesh(const glm::vec3& size, BoxFaces faces, const LightmapUV& lightmap);

}  // namespace glim::sample
