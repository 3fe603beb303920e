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
#include <cstdint>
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

// How a point's capture cube is turned (CaptureOptions::cubeFrame; docs/bake.md "Cube frames").
enum class CubeFrame : uint8_t {
  // The world's axes for every point: neighbouring points see along the same directions, and the
  // horizon of a surface that faces no axis cuts through texels (each counted whole or not at all).
  World,
  // +Z along the point's normal (a normal-aligned hemicube, lightmapper.h's layout): the kept
  // texels are exactly the +Z face and the upper halves of the four side faces, 3N² for even N,
  // and the horizon runs along texel edges. X and Y come from the normal alone (the branchless
  // orthonormal basis of Duff et al. 2017), so points on one plane share their directions.
  Normal,
  // As Normal, turned about the normal by a seeded angle per point (its sample key): the
  // directions' pattern differs from point to point, so what aliases on one point does not
  // repeat on its neighbours.
  Twisted,
};

// Columns: the world directions of the cube's +X, +Y, +Z axes (a rotation: det = +1). World gives
// the identity; Normal and Twisted put +Z on `normal` (unit). `seed` and `key` pick the twist as
// the Embree capture's point hash does (CaptureOptions::seed, CapturePoint::sampleKey or index).
glm::mat3 cubeFrameMatrix(CubeFrame frame, const glm::vec3& normal, uint32_t seed, uint64_t key);

// "world", "normal", "twist" (glimcook's --cube-frame values).
inline const char* cubeFrameName(CubeFrame frame) {
  return frame == CubeFrame::World ? "world" : frame == CubeFrame::Normal ? "normal" : "twist";
}

// Projects radiance[k] (one RGB value per texel of `layout`) to SH, accumulating in double.
math::Sh1Rgb projectCubeToSh(const CubeLayout& layout, const glm::vec3* radiance);

// Same for a scalar signal, in double (tests and references).
std::array<double, 4> projectCubeToSh(const CubeLayout& layout, const double* values);

}  // namespace glim::cook
