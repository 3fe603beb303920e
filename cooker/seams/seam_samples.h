// Seam edges placed in the atlas (docs/bake.md "Seams"): each smooth seam edge of a
// lightmapped instance (seam_edges.h), sampled along its length in both sides' lightmap
// UVs, gives pairs of bilinear footprints — the 4 page texels and weights the runtime's
// bilinear filter reads at the same surface point from either chart. A rendered seam is
// invisible where every pair reads the same value.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/atlas/atlas.h"
#include "cooker/import/scene.h"
#include "cooker/seams/seam_edges.h"

namespace glim::cook {

// What a bilinear lookup at a page point reads: texel (row-major page index) and weight;
// weights sum to 1, zero-weight taps are dropped (count < 4 then).
struct TexelFootprint {
  std::array<uint32_t, 4> texel{};
  std::array<float, 4> weight{};
  int count = 0;
};

// The page point (in texels, centres at i + 0.5, y down the page, as cooker/texels) -> the
// bilinear taps, clamped to the page's edge.
TexelFootprint bilinearFootprint(glm::dvec2 texelPoint, int pageSize);

struct SeamSample {
  int page = 0;
  int instance = -1;
  TexelFootprint side[2];
  glm::vec3 normal{0.0f};  // world space, unit: the mean of the two sides' interpolated normals
};

struct SeamSampleOptions {
  SeamEdgeOptions edges;
  double samplesPerTexel = 3.0;  // along the longer of the edge's two UV images
};

struct SeamSamples {
  std::vector<SeamSample> samples;  // instance by instance in atlas order, edge by edge
  size_t edges = 0;                 // smooth seam edges sampled
  size_t instances = 0;             // instances with at least one
  size_t creases = 0;               // hard-edged seams left alone (over the lightmapped instances)
  size_t nonManifold = 0;
};

SeamSamples sampleSeams(const Scene& scene, const AtlasLayout& atlas, const SeamSampleOptions& options = {});

}  // namespace glim::cook
