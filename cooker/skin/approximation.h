// Texture-free approximations of the pre-integrated skin terms, in the
// functional form of the seed's hand fit ("Pre-Integrated Skin Shading"),
// with its constants folded into scale/bias pairs so every parameter is free
// (the seed's rangeMin/rangeMax/offset triples have only two degrees of
// freedom). docs/skin.md writes the form out.
#pragma once

#include <glm/glm.hpp>

namespace glim::cook::skin {

// Direct term, with x = N.L * 0.5 + 0.5 and s = (r - 2) / 14 from the curvature:
//   t      = sat(x * tScale + tBias)
//   lower  = t*t * lowerScale + lowerBias;  lower.b *= t.b
//   upper  = sat(x * upperScale + upperBias)
//   lt     = sat(x * lerpScale + lerpBias)
//   curve0 = mix(lower, upper, lt*lt)
//   curve1 = sat(x * curve1Scale + curve1Bias)
//   D     ~= mix(curve0, curve1, 1 - (1 - s)^4)
// T = float for shading, double for fitting (finite differences need it).
template <class T>
struct DirectApproxParamsT {
  using V = glm::vec<3, T>;
  V tScale{0}, tBias{0};
  V lowerScale{0}, lowerBias{0};
  V upperScale{0}, upperBias{0};
  V lerpScale{0}, lerpBias{0};
  V curve1Scale{0}, curve1Bias{0};
};
using DirectApproxParams = DirectApproxParamsT<float>;

// Indirect terms, with s as above:
//   ramp0  = (1 - sat(s * zh0Ramp))^4                     (vec2: G, B)
//   zh0    = vec3(1 / (s * zh0RSlope + 0.4), ramp0) * zh0Scale + zh0Bias
//   ramp1  = 1 - sat(s * zh1Ramp)                          (one scalar)
//   zh1    = mix(zh1Upper, (1 - ramp1^3) * zh1LowerScale + zh1LowerBias, (1 - s)^2)
template <class T>
struct IndirectApproxParamsT {
  using V = glm::vec<3, T>;
  T zh0RSlope = 0;
  glm::vec<2, T> zh0Ramp{0};
  V zh0Scale{0}, zh0Bias{0};
  T zh1Ramp = 0;
  V zh1LowerScale{0}, zh1LowerBias{0}, zh1Upper{0};
};
using IndirectApproxParams = IndirectApproxParamsT<float>;

struct SkinFit {
  DirectApproxParams direct;
  IndirectApproxParams indirect;
};

template <class T>
struct ZonalApproxT {
  glm::vec<3, T> zh0{0};
  glm::vec<3, T> zh1{0};
};
using ZonalApprox = ZonalApproxT<float>;

// The forms at x = N.L * 0.5 + 0.5 in [0, 1] and s = (r - 2) / 14 in [0, 1].
template <class T>
glm::vec<3, T> evalDirectForm(const DirectApproxParamsT<T>& p, T x, T s) {
  using V = glm::vec<3, T>;
  const V t = glm::clamp(x * p.tScale + p.tBias, T(0), T(1));
  V lower = t * t * p.lowerScale + p.lowerBias;
  lower.b *= t.b;
  const V upper = glm::clamp(x * p.upperScale + p.upperBias, T(0), T(1));
  const V lt = glm::clamp(x * p.lerpScale + p.lerpBias, T(0), T(1));
  const V curve0 = glm::mix(lower, upper, lt * lt);
  const V curve1 = glm::clamp(x * p.curve1Scale + p.curve1Bias, T(0), T(1));
  const T oneMinusS2 = (T(1) - s) * (T(1) - s);
  return glm::mix(curve0, curve1, T(1) - oneMinusS2 * oneMinusS2);
}

template <class T>
ZonalApproxT<T> evalIndirectForm(const IndirectApproxParamsT<T>& p, T s) {
  using V = glm::vec<3, T>;
  glm::vec<2, T> ramp0 = glm::vec<2, T>(1) - glm::clamp(s * p.zh0Ramp, T(0), T(1));
  ramp0 *= ramp0;
  ramp0 *= ramp0;
  const V multiplier(T(1) / (s * p.zh0RSlope + T(0.4)), ramp0.x, ramp0.y);
  ZonalApproxT<T> out;
  out.zh0 = multiplier * p.zh0Scale + p.zh0Bias;
  const T ramp1 = T(1) - glm::clamp(s * p.zh1Ramp, T(0), T(1));
  const V lower = p.zh1LowerScale * (T(1) - ramp1 * ramp1 * ramp1) + p.zh1LowerBias;
  out.zh1 = glm::mix(p.zh1Upper, lower, (T(1) - s) * (T(1) - s));
  return out;
}

// The seed's constants in this form.
SkinFit handFit();

// s = (r - 2) / 14 from the curvature parameter c (1/r = c * 0.4375 + 0.0625),
// as the seed computes it, in float. c is clamped to [0, 1]; NaN -> 0.
float normalisedRadius(float curvature);

// The approximations at N.L in [-1, 1] and curvature c in [0, 1] (both clamped).
glm::vec3 evalDirectApprox(const SkinFit& fit, float ndotl, float curvature);
ZonalApprox evalIndirectApprox(const SkinFit& fit, float curvature);

// The seed's code transcribed line by line (no folded constants), the
// reference the parameterised form is tested against.
glm::vec3 evalDirectSeedVerbatim(float ndotl, float curvature);
ZonalApprox evalIndirectSeedVerbatim(float curvature);

}  // namespace glim::cook::skin
