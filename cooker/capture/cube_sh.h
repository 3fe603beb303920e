// Projection of an N×N-per-face cube map of incoming radiance onto L1 SH.
// One sample per texel (a ray through its centre) weighted by Y_i(centre) times the
// texel's exact solid angle (area-element formula): the weights sum to exactly 4π,
// and the cube's symmetry cancels most of the midpoint rule's O(h²) error (linear
// radiance: 3e-9 relative at N = 32). Weighting with the exact integral of Y1 over
// each texel instead is worse for point samples (2e-4). The remaining worst case is
// a kink aligned with the texel grid (a cosine lobe about a cube axis or diagonal:
// (h²/24)·jump, 3e-4 at N = 32, against ≤ 4e-5 for generic lobes);
// tests/capture/cube_sh_test.cpp measures each case.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "runtime/math/sh.h"

namespace glim::cook {

struct CubeLayout {
  int n = 0;                                  // texels per face edge
  std::vector<glm::vec3> centres;             // unit direction through each texel centre, 6·n·n
  std::vector<std::array<double, 4>> weights; // Y_i(centre) · solid angle of each texel
  std::vector<double> solidAngles;            // exact solid angle of each texel
  size_t texelCount() const { return centres.size(); }
  // Texel index of face f (0..5 = +X −X +Y −Y +Z −Z), column i, row j.
  size_t index(int face, int i, int j) const { return (size_t(face) * size_t(n) + size_t(j)) * size_t(n) + size_t(i); }
};

CubeLayout makeCubeLayout(int n);

// Unit direction through cube face `face` at face coordinates (s, t) in [−1, 1].
glm::dvec3 cubeDirection(int face, double s, double t);

// Projects radiance[k] (one RGB value per texel of `layout`) to SH, accumulating in double.
math::Sh1Rgb projectCubeToSh(const CubeLayout& layout, const glm::vec3* radiance);

// Same for a scalar signal, in double (tests and references).
std::array<double, 4> projectCubeToSh(const CubeLayout& layout, const double* values);

}  // namespace glim::cook
