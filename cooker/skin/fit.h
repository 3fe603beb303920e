// Automatic fit of the texture-free skin approximations to the exact
// pre-integrated terms: Levenberg-Marquardt (Eigen) over the parameters of the
// hand fit's functional form, started from the hand fit, run again by the
// cooker whenever the profile or the parameterisation changes. Deterministic:
// single-threaded, fixed grids, fixed order. docs/skin.md, "Automatic fit".
#pragma once

#include <string>
#include <vector>

#include "cooker/skin/approximation.h"
#include "cooker/skin/approximation_error.h"
#include "cooker/skin/reference_samples.h"

namespace glim::cook::skin {

struct FitOptions {
  SkinConvention convention = SkinConvention::Glim;
  // Fit grid: the union of radii uniform in r over [2, 16] mm and radii
  // uniform in the curvature parameter (dense at small r, where the terms
  // bend most), by N.L uniform over [-1, 1]. The defaults (0.5 mm, 0.05)
  // contain the grid of the hand fit's quoted errors (docs/skin.md).
  int radii = 29;
  int curvatureRadii = 33;
  int ndotls = 41;
  // After the least-squares solve, a second solve minimises sum |e|^p, which
  // pulls the maximum error down; 0 disables it.
  int minimaxPower = 8;
  int maxEvaluations = 4000;  // per parameter block and stage
  QuadratureOptions quadrature;
};

// One independently fitted group of parameters (a channel of the direct term,
// a channel of ZH0, or all of ZH1, whose ramp is shared by its channels).
struct FitBlockReport {
  std::string name;
  bool improved = false;  // false: the start (hand fit) was kept
  int stage = 0;          // 0 = start kept, 1 = least squares, 2 = L^p refinement
  long evaluations = 0;
};

struct FitReport {
  ApproximationError start;   // on the fit grid
  ApproximationError fitted;  // on the fit grid
  std::vector<FitBlockReport> blocks;
};

// Fits from `start` (usually handFit()) to `reference`. A block whose fitted
// max or mean error would exceed the start's on any of its channels keeps the
// start's parameters, so the result never regresses on the fit grid.
SkinFit fitSkinApproximation(const ReferenceSamples& reference, const SkinFit& start,
                             const FitOptions& options, FitReport* report = nullptr);

// The fit grid the options describe.
SampleGrid fitGrid(const FitOptions& options);

// Samples the profile on the options' grid and fits from the hand fit.
SkinFit fitSkinApproximation(const SkinProfile& profile, const FitOptions& options,
                             FitReport* report = nullptr);

}  // namespace glim::cook::skin
