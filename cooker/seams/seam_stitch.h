// The least-squares seam stitch (docs/bake.md "Seams"), after "seamless lightmaps" as The
// Witness's lightmap seam optimisation (and Sloan's) formulate it: for every seam sample
// pair (seam_samples.h), the two sides' bilinear lookups should agree; the texels they read
// should stay near their baked values. Per channel, over the texels of a page that some
// pair reads (and that hold lighting: dilated padding counts, empty texels never move):
//   minimise  Σ_pairs (bilinear_A(x) − bilinear_B(x))²  +  λ Σ_texels (x − x_baked)²
// — normal equations (DᵀD + λI) δ = −Dᵀ D x_baked for the change δ, factorised once per page
// by Eigen's SimplicialLDLT and solved for each channel. No other texel changes.
//   stitchLightmapSeams: the 12 SH channels (4 coefficients × RGB), before the encode.
//   stitchEncodedSeams: the 7 encoded channels (L0, L1/L0 ×3, chroma ×2, distance field)
//     after it, in code units — the encode is not linear and rounds each texel alone, so the
//     float stitch alone leaves up to a code of seam; this solves in code space, rounds, and
//     moves single codes by ±1 while that lowers the same objective.
// Single-threaded and deterministic: the same input gives the same bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "cooker/encode/encode_lightmap.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/seams/seam_samples.h"
#include "runtime/math/sh.h"

namespace glim::cook {

struct SeamStitchOptions {
  // Weight of a texel's distance from its baked value against a pair's squared difference.
  // Small: the solution tends to the smallest change that makes every pair agree.
  double lambda = 1e-4;
  int polishSweeps = 32;  // stitchEncodedSeams: passes of ±1 code moves at most
};

struct SeamStitchStats {
  size_t pairs = 0;         // sample pairs stitched
  size_t skippedPairs = 0;  // pairs reading a texel without lighting (nothing to stitch there)
  size_t texels = 0;        // texels free to move
  size_t codeMoves = 0;     // stitchEncodedSeams: ±1 moves after rounding
  // stitchEncodedSeams: the largest |A − B| over the pairs and channels, in codes, of the
  // bytes it was given and of the bytes it leaves.
  double maxCodeGapBefore = 0.0, maxCodeGapAfter = 0.0;
};

// The texels a stitch moved, with their values before it, per page (sorted by texel).
using StitchedTexels = std::vector<std::vector<std::pair<uint32_t, math::Sh1Rgb>>>;

SeamStitchStats stitchLightmapSeams(LightmapLighting& lighting, const SeamSamples& seams,
                                    const SeamStitchOptions& options = {}, StitchedTexels* original = nullptr);

// `hasLighting` ([page][texel]): the texels the encode filled (LightmapLighting::valid).
SeamStitchStats stitchEncodedSeams(EncodedLightmap& encoded, const std::vector<std::vector<uint8_t>>& hasLighting,
                                   const SeamSamples& seams, const SeamStitchOptions& options = {});

}  // namespace glim::cook
