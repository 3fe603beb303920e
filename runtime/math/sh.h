// Real orthonormal spherical harmonics, order 1 (4 coefficients), with the basis
// docs/lightmap-encoding.md ("Input") uses: Y0 = 0.282095, Y1 = 0.488603·y, Y2 = 0.488603·z, Y3 = 0.488603·x.
// Shared by the cooker (projection, accumulation) and the runtime (probe evaluation).
#pragma once

#include <array>

#include <glm/glm.hpp>

namespace glim::math {

constexpr double kShY0 = 0.28209479177387814;  // 1 / (2 sqrt(pi))
constexpr double kShY1 = 0.48860251190291992;  // sqrt(3) / (2 sqrt(pi))
// Cosine-lobe convolution (irradiance) factors: pi*Y0 and (2pi/3)*Y1.
constexpr double kShIrradiance0 = 0.88622692545275801;
constexpr double kShIrradiance1 = 1.0233267079464885;
// For a non-negative function, |(L1, L2, L3)| <= sqrt(3) * L0.
constexpr double kShL1Bound = 1.7320508075688772;

// Basis values at a unit direction, in coefficient order 0..3.
template <class T>
inline std::array<T, 4> shBasis(const glm::tvec3<T>& d) {
  return {T(kShY0), T(kShY1) * d.y, T(kShY1) * d.z, T(kShY1) * d.x};
}

// L1 SH of one scalar signal.
struct Sh1 {
  std::array<float, 4> c{0.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 l1() const { return {c[3], c[1], c[2]}; }  // (x, y, z) of the linear band
};

// L1 SH of RGB radiance: c[i] is the RGB value of coefficient i.
struct Sh1Rgb {
  std::array<glm::vec3, 4> c{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};

  Sh1 channel(int k) const { return {{c[0][k], c[1][k], c[2][k], c[3][k]}}; }
  Sh1Rgb& operator+=(const Sh1Rgb& o) {
    for (int i = 0; i < 4; ++i) c[i] += o.c[i];
    return *this;
  }
  Sh1Rgb operator*(float s) const {
    Sh1Rgb r = *this;
    for (auto& v : r.c) v *= s;
    return r;
  }
};

// Radiance reconstructed in direction d (may be negative: L1 rings).
inline float shEvaluate(const Sh1& s, const glm::vec3& d) {
  auto y = shBasis<float>(d);
  return s.c[0] * y[0] + s.c[1] * y[1] + s.c[2] * y[2] + s.c[3] * y[3];
}

// Irradiance on a surface with unit normal n from incoming radiance s
// (cosine lobe convolved in SH): E(n) = 0.886227 L0 + 1.023327 (L1 . n).
inline float shIrradiance(const Sh1& s, const glm::vec3& n) {
  return float(kShIrradiance0) * s.c[0] +
         float(kShIrradiance1) * (s.c[3] * n.x + s.c[1] * n.y + s.c[2] * n.z);
}

inline glm::vec3 shIrradiance(const Sh1Rgb& s, const glm::vec3& n) {
  return float(kShIrradiance0) * s.c[0] +
         float(kShIrradiance1) * (s.c[3] * n.x + s.c[1] * n.y + s.c[2] * n.z);
}

}  // namespace glim::math
