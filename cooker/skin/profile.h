// The skin diffusion profile: a sum of Gaussians per RGB channel (d'Eon &
// Luebke, GPU Gems 3 ch. 14), and the two conventions in which it is
// pre-integrated. Distances are in millimetres, variances in mm^2.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace glim::cook::skin {

// Glim: 2D-normalised Gaussians e^{-d^2/2v} / (2 pi v), ring over +-pi (docs/skin.md "Profile").
// Penner: 1D-normalised Gaussians e^{-d^2/2v'} / sqrt(2 pi v') with v' = 1.414 v and a
// ring over +-pi/2, as in GPU Pro 2's appendix; the seed's hand fit was made in it.
enum class SkinConvention { Glim, Penner };

const char* conventionName(SkinConvention convention);

struct SkinGaussian {
  double variance = 0.0;     // mm^2
  glm::dvec3 weight{0.0};    // per RGB channel
};

struct SkinProfile {
  std::vector<SkinGaussian> gaussians;
};

// The six-Gaussian skin fit of d'Eon & Luebke.
SkinProfile dEonLuebkeProfile();

// R(d) per channel for a distance d in mm.
glm::dvec3 evalProfile(const SkinProfile& profile, SkinConvention convention, double distanceMm);

// Half-width of the ring integral in radians: pi (Glim) or pi/2 (Penner).
double ringHalfAngle(SkinConvention convention);

}  // namespace glim::cook::skin
