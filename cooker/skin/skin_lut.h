// The pre-integrated skin LUTs: D(N.L, c) and ZH0/ZH1(c) sampled on a grid
// uniform in N.L in [-1, 1] and in the curvature parameter c in [0, 1] (1/r
// linear, as the seed's texture is addressed). A LUT is reference samples on
// that grid; the export functions write it as images and tables.
#pragma once

#include <string>

#include "cooker/skin/reference_samples.h"
#include "platform/result.h"

namespace glim::cook::skin {

struct SkinLutOptions {
  int ndotlSamples = 256;     // columns: N.L_i = -1 + 2 i / (n - 1)
  int curvatureSamples = 64;  // rows: c_j = j / (n - 1), r_j = 1 / (c_j 0.4375 + 0.0625) mm
  QuadratureOptions quadrature;
};

using SkinLut = ReferenceSamples;

SkinLut buildSkinLut(const SkinProfile& profile, SkinConvention convention,
                     const SkinLutOptions& options = {});

// Direct term image: width = N.L samples, height = curvature samples, row 0 =
// c 0 (r = 16 mm). ".exr": 32-bit float RGB; ".png": 16-bit RGB (D is in [0, 1]).
Status writeDirectLutImage(const SkinLut& lut, const std::string& path);

// Indirect image: width = curvature samples, row 0 = ZH0, row 1 = ZH1 (the
// seed's layout). ".exr": raw float; ".png": 16-bit, remapped as the seed does,
// stored = (value - 0.75) / (1.05 - 0.75); a value outside that range is an error.
Status writeIndirectLutImage(const SkinLut& lut, const std::string& path);

// CSV tables: direct (curvature, radius_mm, ndotl, r, g, b) and indirect
// (curvature, radius_mm, zh0 r g b, zh1 r g b).
Status writeDirectLutCsv(const SkinLut& lut, const std::string& path);
Status writeIndirectLutCsv(const SkinLut& lut, const std::string& path);

// A C++ header with both tables as constexpr float arrays in namespace `symbol`.
Status writeLutCppTable(const SkinLut& lut, const std::string& path, const std::string& symbol);

// Writes `contents` to path.tmp, then renames over path (nothing half-written).
Status writeTextFileAtomically(const std::string& path, const std::string& contents);

}  // namespace glim::cook::skin
