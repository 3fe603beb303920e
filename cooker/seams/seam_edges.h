// Chart seams of a mesh (docs/bake.md "Seams"): edges where the surface is continuous but
// its lightmap UVs are not — the two triangles of the edge put the same surface points at
// two places of the lightmap, so two sets of texels stand for one point and, baked
// separately, disagree. Positions are welded with a tolerance relative to the mesh's size
// (split vertices coincide); an edge is a seam when its two triangles give either end a
// different TEXCOORD_1. Seams whose two sides' vertex normals differ (hard edges, creases)
// are counted and left alone: lighting there may differ on purpose. Object space, per mesh:
// what cooker/plan counts and cooker/seams/seam_samples.h samples in the atlas.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook {

struct SeamEdgeOptions {
  double weldTolerance = 1e-5;          // × the mesh's bounding-box diagonal: closer positions are one point
  double maxNormalAngleDegrees = 15.0;  // both ends' normals within this of each other: smooth, stitched
  double uvTolerance = 1e-6;            // TEXCOORD_1 units: ends farther apart on the two sides make a seam
};

// One side of a seam edge: the triangle and its attributes at the edge's two ends.
struct SeamEdgeSide {
  int primitive = -1;
  uint32_t triangle = 0;  // in the primitive's index list / 3
  glm::vec2 uv[2]{};      // TEXCOORD_1 at end 0 and end 1
  glm::vec3 normal[2]{};  // object-space unit normal (the vertex's, else the triangle's)
};

struct SeamEdge {
  glm::vec3 position[2]{};  // object space, the welded ends
  SeamEdgeSide side[2];
};

struct MeshSeams {
  std::vector<SeamEdge> edges;  // smooth seams: stitched
  size_t creases = 0;           // UV seams across a hard edge (normals differ): left alone
  size_t nonManifold = 0;       // welded edges of more than two triangles: left alone
};

// Deterministic: edges in order of their welded end points. A mesh whose primitives lack
// TEXCOORD_1 has no seams.
MeshSeams findMeshSeams(const Mesh& mesh, const SeamEdgeOptions& options = {});

}  // namespace glim::cook
