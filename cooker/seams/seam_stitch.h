// The least-squares seam stitch (docs/bake.md "Seams"), after the "seamless lightmaps"
// formulation of The Witness's lightmap seam optimisation (and Sloan's): for every seam
// sample pair (seam_samples.h) the two sides' bilinear lookups should agree, and the texels
// they read should stay near their baked values. Per channel, over the texels of a page that
// some pair reads and that hold lighting (dilated padding counts; empty texels never move):
//   minimise  Σ_pairs (bilinear_A(x) − bilinear_B(x))²  +  λ Σ_texels (x − x_baked)²,
// i.e. (DᵀD + λI) δ = −Dᵀ D x_baked for the change δ: one matrix per page, factorised once by
// Eigen's SimplicialLDLT (buildSeamSystems) and solved for every channel of both steps:
//   stitchLightmapSeams: the 12 float SH channels (4 coefficients × RGB), before the encode;
//   stitchEncodedSeams: the 7 encoded channels (L0, L1/L0 ×3, chroma ×2, distance field)
//     after it, in codes. The encode is not linear (a square root, ratios to L0, a
//     chromaticity) and rounds each texel alone, so the float stitch leaves gaps of codes.
//     Each channel is solved in code space and rounded; single codes then move by ±1 while
//     that lowers the same objective; then single codes of any channel move while that
//     lowers the gap of the decoded irradiance (filtered, then decoded, as the runtime does),
//     since half a code in each of several channels still adds up to a visible gap where L0
//     is bright.
// No other texel changes. Single-threaded and deterministic.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/encode/encode_lightmap.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/seams/seam_samples.h"
#include "runtime/math/sh.h"

namespace glim::cook {

struct SeamStitchOptions {
  // Weight of a texel's distance from its baked value against a pair's squared difference.
  // Small: the solution tends to the smallest change that makes every pair agree.
  double lambda = 1e-4;
  int codeSweeps = 32;       // passes of ±1 moves per channel, at most
  int decodedSweeps = 8;     // passes of ±1 moves against the decoded irradiance, at most
  // The decoded gap is measured at the pair's normal and, with this weight, at the four
  // normals 45° from it (seamPairNormals), so that the direction (L1) agrees too, as
  // normal-mapped shading reads it; 0 = the pair's normal alone.
  double tiltWeight = 0.25;
};

struct PageSeamSystem;  // one page's pairs, free texels and factorised normal equations

// Every page's system. Holds pointers into the SeamSamples it was built from.
struct SeamSystems {
  std::vector<std::shared_ptr<const PageSeamSystem>> pages;  // null: no pair on that page
  size_t pairs = 0;         // sample pairs stitched
  size_t skippedPairs = 0;  // pairs reading a texel without lighting (nothing to stitch there)
  size_t texels = 0;        // texels free to move
  double lambda = 0.0;
};

// `hasLighting` ([page][texel]): LightmapLighting::valid, the texels the encode fills.
SeamSystems buildSeamSystems(const SeamSamples& seams, const std::vector<std::vector<uint8_t>>& hasLighting,
                             const SeamStitchOptions& options = {});

// The texels a stitch moved, with their values before it, per page (sorted by texel).
using StitchedTexels = std::vector<std::vector<std::pair<uint32_t, math::Sh1Rgb>>>;

void stitchLightmapSeams(LightmapLighting& lighting, const SeamSystems& systems, StitchedTexels* original = nullptr);

struct EncodedStitchStats {
  size_t codeMoves = 0;     // ±1 moves after rounding, channel by channel
  size_t decodedMoves = 0;  // then ±1 moves against the decoded irradiance
  // The largest |A − B| over the pairs and channels, in codes, as given and as left.
  double maxCodeGapBefore = 0.0, maxCodeGapAfter = 0.0;
};

// `irradianceRange`: decodedIrradianceRange (seam_discontinuity.h) of the lighting as baked,
// what decoded gaps are measured against.
EncodedStitchStats stitchEncodedSeams(EncodedLightmap& encoded, const SeamSystems& systems,
                                      const glm::vec3& irradianceRange, const SeamStitchOptions& options = {});

}  // namespace glim::cook
