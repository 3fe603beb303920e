// Pre-integrated skin (Penner 2011): the diffusion profile integrated around a
// ring of radius r lit from angle theta gives the direct term D(theta, r); its
// projection onto zonal harmonics over the whole sphere gives the indirect
// ZH0/ZH1 convolution coefficients. The maths is in docs/skin.md.
#pragma once

#include <glm/glm.hpp>

#include "cooker/skin/profile.h"
#include "cooker/skin/quadrature.h"

namespace glim::cook::skin {

// The ring radii the LUTs and the fit cover, in mm.
constexpr double kMinRadiusMm = 2.0;
constexpr double kMaxRadiusMm = 16.0;

// Lambert's convolution coefficients, the r -> infinity limit of the indirect term.
constexpr double kLambertZH0 = 0.886226925452758;  // pi * Y0
constexpr double kLambertZH1 = 1.023326707946489;  // (2 pi / 3) * 0.488603

// Clamps r to [2, 16] mm; NaN maps to 16 (the Lambert-like end).
double clampRadius(double radiusMm);

// The seed's curvature parameter c in [0, 1]: 1/r = c (0.5 - 0.0625) + 0.0625,
// so c = 0 is r = 16 mm and c = 1 is r = 2 mm. Inputs are clamped; NaN -> c = 0.
double radiusFromCurvature(double curvature);
double curvatureFromRadius(double radiusMm);

// D(theta, r) per channel at any ring radius r > 0 mm (no clamping; r <= 0 or
// NaN gives the r -> infinity limit, the clamped cosine). cos(theta) = N.L in
// [-1, 1] (clamped).
glm::dvec3 integrateDirectRing(const SkinProfile& profile, SkinConvention convention, double ndotl,
                               double radiusMm, const QuadratureOptions& options = {});

// D(theta, r) per channel with r clamped to [2, 16] mm, the LUTs' range.
glm::dvec3 integrateDirect(const SkinProfile& profile, SkinConvention convention, double ndotl,
                           double radiusMm, const QuadratureOptions& options = {});

struct ZonalCoefficients {
  glm::dvec3 zh0{0.0};  // multiplies the SH L0 of incoming light
  glm::dvec3 zh1{0.0};  // multiplies (L1 vector . n)
};

// The same at any r > 0 (no clamping).
ZonalCoefficients integrateIndirectRing(const SkinProfile& profile, SkinConvention convention,
                                        double radiusMm, const QuadratureOptions& options = {});

// ZH_l(r) = 2 pi c_l Int_0^pi D(theta, r) P_l(cos theta) sin theta d theta, c_0 = Y0,
// c_1 = 0.488603: Lambert gives 0.886227 / 1.023327.
// r is clamped to [2, 16] mm.
ZonalCoefficients integrateIndirect(const SkinProfile& profile, SkinConvention convention,
                                    double radiusMm, const QuadratureOptions& options = {});

}  // namespace glim::cook::skin
