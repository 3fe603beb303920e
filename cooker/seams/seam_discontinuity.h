// How visible the seams are in a baked level (docs/bake.md "Seams"): at every seam sample
// pair, each side's bilinear footprint filters the two RGBA8 lightmap pages and decodes the
// result as the runtime's shader does (filter first, decode after; lightmap_codec.h), the
// irradiance evaluated along the pair's normal; the gap is the largest RGB channel of
// |E_A − E_B| over that channel's range, the brightest decoded irradiance of any valid texel.
// The same gap at normals tilted 45° from the pair's says whether the directional part (L1)
// agrees too, as normal-mapped shading reads it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/seams/seam_samples.h"
#include "cooker/texels/texels.h"
#include "runtime/format/level.h"

namespace glim::cook {

struct SeamDiscontinuity {
  size_t pairs = 0;              // pairs measured (those reading only texels with lighting)
  double max = 0.0, mean = 0.0;  // gap / range
  size_t visible = 0;            // pairs whose gap is above 1/255 of the range
  double maxTilted = 0.0;        // the largest gap at the four tilted normals
};

// A pair's normal and the four normals 45° from it (towards ± two tangents).
struct SeamPairNormals {
  glm::vec3 n[5];
};
SeamPairNormals seamPairNormals(const glm::vec3& normal);

// Per RGB channel, the largest decoded irradiance at a valid texel's normal.
glm::vec3 decodedIrradianceRange(const std::vector<format::LightmapPage>& pages, float maxLuma, const TexelSet& texels);

// The decoded irradiance a bilinear lookup of `f` sees along `normal`.
glm::vec3 decodedIrradianceAt(const format::LightmapPage& page, const TexelFootprint& f, float maxLuma,
                              const glm::vec3& normal);

// `hasLighting` ([page][texel], LightmapLighting::valid): pairs reading other texels are not
// measured (the stitch leaves them too).
SeamDiscontinuity measureSeamDiscontinuity(const SeamSamples& seams, const std::vector<format::LightmapPage>& pages,
                                           float maxLuma, const glm::vec3& range,
                                           const std::vector<std::vector<uint8_t>>& hasLighting);

}  // namespace glim::cook
