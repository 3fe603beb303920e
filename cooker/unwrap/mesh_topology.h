// A mesh's triangles as one welded surface: every primitive's triangles in one
// list, vertices merged where their positions are equal, and each triangle's
// neighbour across each edge (docs/bake.md "Unwrap"). What chart segmentation
// and parametrisation work on; the split back into primitives' vertices is
// unwrap_mesh.cpp's.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook::unwrap {

struct WeldedMesh {
  std::vector<glm::dvec3> points;     // welded positions
  std::vector<uint32_t> corners;      // 3 welded point indices per triangle
  std::vector<uint32_t> primitive;    // per triangle: its primitive in the mesh
  std::vector<uint32_t> firstIndex;   // per triangle: its first index in that primitive's index list
  std::vector<glm::dvec3> normals;    // per triangle, unit; zero for a zero-area triangle
  std::vector<double> areas;          // per triangle
  // Per triangle and edge k (corner k to k+1): the triangle across it, or -1 at a
  // boundary, a non-manifold edge or a neighbour of opposite winding.
  std::vector<int32_t> neighbours;
  size_t zeroAreaTriangles = 0;
  size_t nonManifoldEdges = 0;        // edges shared by more than two triangles
  size_t flippedEdges = 0;            // edges whose two triangles wind the same way

  size_t triangleCount() const { return areas.size(); }
  bool zeroArea(size_t t) const { return normals[t] == glm::dvec3(0.0); }
};

WeldedMesh weldMesh(const Mesh& mesh);

}  // namespace glim::cook::unwrap
