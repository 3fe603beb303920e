// Per-vertex mean curvature of a triangle mesh, and its mapping to the skin
// curvature parameter the runtime reads as a vertex attribute (no curvature
// texture, so no texture unit). The estimator is in docs/skin.md, "Curvature".
#pragma once

#include <string>
#include <vector>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook::skin {

struct CurvatureOptions {
  // Vertices closer than this fraction of the bounds diagonal are one point
  // (seams split vertices; the estimate must not see a hole there).
  float weldTolerance = 1e-6f;
  // Passes of neighbour averaging over the welded mesh after the estimate.
  // Scanned meshes carry vertex-scale bumps (LeePerrySmith: median 11 degrees
  // between the normals of neighbouring vertices) that are no curvature the
  // millimetre-scale scattering sees; each pass averages a vertex with its
  // one-ring, widening the scale by about one edge. A constant field (sphere,
  // cylinder, plane) is unchanged.
  int smoothingPasses = 0;
};

struct MeshCurvature {
  std::vector<float> meanCurvature;  // signed, 1/metre (convex > 0), one per input vertex
  size_t weldedVertexCount = 0;      // distinct positions after welding
  size_t isolatedVertexCount = 0;    // welded vertices on no usable edge (curvature 0)
  size_t degenerateEdgeCount = 0;    // edges of (near) zero length, skipped
  size_t fallbackVertexCount = 0;    // too few edge directions for the quadratic fit
};

// `context` names the primitive in error messages ("Head.glb: mesh 0 primitive 1").
// Fails on indices out of range, a normal count that differs from the
// position count, a partial triangle, or non-finite positions.
Result<MeshCurvature> estimateMeshCurvature(const Primitive& primitive, const std::string& context,
                                            const CurvatureOptions& options = {});

// Maps |mean curvature| (1/metre) to the skin parameter c in [0, 1]:
// 1/r [1/mm] = |H| * curvatureScale / 1000, c = (1/r - 1/16) / (1/2 - 1/16), clamped.
// NaN or infinite input gives 0 (r = 16 mm, the Lambert-like end).
float skinCurvatureParameter(float meanCurvaturePerMetre, float curvatureScale);

// The vertex attribute: estimateMeshCurvature then skinCurvatureParameter.
Result<std::vector<float>> computeSkinCurvature(const Primitive& primitive, const SkinParams& skin,
                                                const std::string& context,
                                                const CurvatureOptions& options = {});

}  // namespace glim::cook::skin
