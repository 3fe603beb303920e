// One chart flattened to the plane (docs/bake.md "Unwrap"): a planar chart is
// projected onto its plane (no distortion); any other by least-squares conformal
// maps (Lévy et al. 2002, LSCM) with two pinned vertices, solved by a sparse
// Cholesky factorisation (Eigen). A solution that folds a triangle over falls
// back to the projection onto the plane of the chart's mean normal, which keeps
// every triangle's orientation inside a normal cone under 90°. The result is
// scaled so that its area is the chart's surface area (stretch 1 on average).
// Also Sander et al.'s (2001) L2 and L∞ stretch of a parametrisation.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/unwrap/mesh_topology.h"

namespace glim::cook::unwrap {

enum class ChartMethod : uint8_t { Projection, Lscm, ProjectionAfterFold };

struct ChartUv {
  std::vector<uint32_t> points;  // welded points of the chart, ascending
  std::vector<glm::dvec2> uv;    // per point, in surface units (metres in object space)
  ChartMethod method = ChartMethod::Projection;
};

// `triangles`: the chart's triangles (indices into mesh), none of zero area.
ChartUv parametriseChart(const WeldedMesh& mesh, const std::vector<uint32_t>& triangles);

struct Stretch {
  double l2 = 1.0;    // sqrt(Σ L2(T)² A(T) / Σ A(T)), normalised by the ratio of surface to UV area
  double lInf = 1.0;  // max over triangles of the largest singular value, normalised the same way
  size_t flipped = 0; // triangles of zero or negative UV area
};

// Stretch of the triangles given, whose corners' UVs are uv[3t..3t+2] against the
// points p[3t..3t+2].
Stretch measureStretch(const std::vector<glm::dvec3>& p, const std::vector<glm::dvec2>& uv);

// Stretch of a chart's triangles under its parametrisation.
Stretch chartStretch(const WeldedMesh& mesh, const std::vector<uint32_t>& triangles, const ChartUv& uv);

}  // namespace glim::cook::unwrap
