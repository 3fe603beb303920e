// Automatic lightmap UVs (docs/bake.md "Unwrap"): a mesh's surface is welded,
// segmented into charts (normal-cone region growing with a seam cost), each chart
// flattened (projection or LSCM), the charts packed into one texel layout at least
// `padding` texels apart, and the vertices split along the chart seams. The mesh's
// primitives then carry the generated TEXCOORD_1 (uv1 = layout texel / layout
// size, so [0, 1]²) and Mesh::lightmapGrid says which layout, so that the atlas
// gives the mesh's instances whole texels (cooker/atlas). Deterministic: the same
// mesh and options give the same bytes, whatever the thread count.
#pragma once

#include <string>
#include <vector>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct UnwrapOptions {
  double texelsPerUnit = 16.0;     // layout density, texels per object-space unit
  int padding = 2;                 // texels between the rectangles of neighbouring charts (≥ 2)
  int maxLayoutSize = 4096;        // larger layouts are made at a lower density (warned)
  double maxConeAngleDegrees = 80; // a chart's normals lie within this angle of its mean normal
  double maxChartStretch = 1.05;   // a chart flattened with more L2 stretch is split (narrower cone)
  int threads = 0;                 // 0 = all cores; the result does not depend on it
  int packAttempts = 3;            // strip widths the chart packer tries (cooker/unwrap/pack_charts.h)
};

struct UnwrapStats {
  int charts = 0;
  int width = 0, height = 0;       // layout, texels
  double texelsPerUnit = 0.0;      // the density it was made at (lower than asked when reduced)
  double l2Stretch = 1.0, lInfStretch = 1.0;  // Sander et al. 2001, over the mesh
  double occupancy = 0.0;          // chart area in texels / layout texels
  double rectOccupancy = 0.0;      // chart rectangles' texels / layout texels
  double texelOccupancy = 0.0;     // texels the charts touch (conservative raster) / layout texels
  size_t triangles = 0;
  size_t verticesBefore = 0, verticesAfter = 0;
  size_t lscmCharts = 0, projectedCharts = 0, foldedCharts = 0;  // how each chart was flattened
  size_t zeroAreaTriangles = 0, nonManifoldEdges = 0, flippedEdges = 0;
  double seconds = 0.0;
  std::vector<int32_t> chartOfTriangle;  // in mesh order (primitive by primitive); -1 zero-area
  std::vector<std::string> warnings;     // each names the mesh
};

// Replaces every primitive's uv1 (vertices split where charts meet) and sets
// mesh.lightmapGrid. `label` names the mesh in warnings and errors
// ("FlightHelmet.gltf: mesh 3 'Hose'"). An error leaves the mesh unchanged.
Result<UnwrapStats> unwrapMesh(Mesh& mesh, const UnwrapOptions& options, const std::string& label);

}  // namespace glim::cook
