#include "cooker/capture/cube_sh.h"

#include <cmath>

namespace glim::cook {

namespace {

// Solid angle of the part of a face (at distance 1) between the origin corner and (x, y).
double areaElement(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

uint64_t mix64(uint64_t x) {  // splitmix64's finaliser, as the Embree capture's point hash
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

glm::dvec3 cubeDirection(int face, double s, double t) {
  glm::dvec3 d;
  switch (face) {  // OpenGL cube map conventions
    case 0: d = {1.0, -t, -s}; break;
    case 1: d = {-1.0, -t, s}; break;
    case 2: d = {s, 1.0, t}; break;
    case 3: d = {s, -1.0, -t}; break;
    case 4: d = {s, -t, 1.0}; break;
    default: d = {-s, -t, -1.0}; break;
  }
  return glm::normalize(d);
}

glm::mat3 cubeFrameMatrix(CubeFrame frame, const glm::vec3& normal, uint32_t seed, uint64_t key) {
  if (frame == CubeFrame::World) return glm::mat3(1.0f);
  const glm::vec3 n = normal;
  // Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin 2017, "Building an Orthonormal
  // Basis, Revisited": right-handed (b1 × b2 = n), continuous except across n.z = 0's sign.
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  glm::vec3 b1(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  glm::vec3 b2(b, sign + n.y * n.y * a, -n.y);
  if (frame == CubeFrame::Twisted) {
    // A quarter turn covers every pattern (the cube's faces repeat every 90° about +Z).
    const uint64_t h = mix64(mix64((uint64_t(seed) << 32) ^ key) ^ 0x7715A11CE0000000ull);
    const double angle = 0.5 * 3.14159265358979323846 * double(h >> 40) / double(1 << 24);
    const float c = float(std::cos(angle)), s = float(std::sin(angle));
    const glm::vec3 t1 = c * b1 + s * b2, t2 = c * b2 - s * b1;
    b1 = t1;
    b2 = t2;
  }
  return glm::mat3(b1, b2, n);
}

CubeLayout makeCubeLayout(int n) {
  CubeLayout layout;
  layout.n = n;
  const size_t count = size_t(6) * size_t(n) * size_t(n);
  layout.centres.resize(count);
  layout.weights.resize(count);
  layout.solidAngles.resize(count);
  const double h = 2.0 / n;
  for (int face = 0; face < 6; ++face) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        double s0 = -1.0 + i * h, s1 = s0 + h;
        double t0 = -1.0 + j * h, t1 = t0 + h;
        size_t k = layout.index(face, i, j);
        glm::dvec3 c = cubeDirection(face, 0.5 * (s0 + s1), 0.5 * (t0 + t1));
        layout.centres[k] = glm::vec3(c);
        double omega = areaElement(s1, t1) - areaElement(s0, t1) - areaElement(s1, t0) + areaElement(s0, t0);
        layout.solidAngles[k] = omega;
        layout.weights[k] = {math::kShY0 * omega, math::kShY1 * c.y * omega, math::kShY1 * c.z * omega,
                             math::kShY1 * c.x * omega};
      }
    }
  }
  return layout;
}

math::Sh1Rgb projectCubeToSh(const CubeLayout& layout, const glm::vec3* radiance) {
  std::array<glm::dvec3, 4> acc{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  for (size_t k = 0; k < layout.texelCount(); ++k) {
    glm::dvec3 r(radiance[k]);
    const auto& w = layout.weights[k];
    for (int i = 0; i < 4; ++i) acc[i] += w[i] * r;
  }
  math::Sh1Rgb out;
  for (int i = 0; i < 4; ++i) out.c[i] = glm::vec3(acc[i]);
  return out;
}

std::array<double, 4> projectCubeToSh(const CubeLayout& layout, const double* values) {
  std::array<double, 4> acc{0.0, 0.0, 0.0, 0.0};
  for (size_t k = 0; k < layout.texelCount(); ++k)
    for (int i = 0; i < 4; ++i) acc[i] += layout.weights[k][i] * values[k];
  return acc;
}

}  // namespace glim::cook
