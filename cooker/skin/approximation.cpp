#include "cooker/skin/approximation.h"

#include <algorithm>
#include <cmath>

namespace glim::cook::skin {
namespace {

glm::vec3 sat(const glm::vec3& v) { return glm::clamp(v, 0.0f, 1.0f); }
float sat(float v) { return std::clamp(v, 0.0f, 1.0f); }

float cleanUnit(float v, float fallback) {
  return std::isnan(v) ? fallback : std::clamp(v, -1.0f, 1.0f);
}

}  // namespace

SkinFit handFit() {
  SkinFit f;
  DirectApproxParams& d = f.direct;
  // t = sat(x / (max - min) + (offset + min) / (min - max)), min (0, .3, .3), max (1, .7, .7),
  // offset (0, .06, .06).
  d.tScale = glm::vec3(1.0f) / (glm::vec3(1.0f, 0.7f, 0.7f) - glm::vec3(0.0f, 0.3f, 0.3f));
  d.tBias = (glm::vec3(0.0f, 0.06f, 0.06f) + glm::vec3(0.0f, 0.3f, 0.3f)) /
            (glm::vec3(0.0f, 0.3f, 0.3f) - glm::vec3(1.0f, 0.7f, 0.7f));
  d.lowerScale = {0.65f, 0.5f, 0.9f};
  d.lowerBias = {0.045f, 0.0f, 0.0f};
  d.upperScale = {1.75f, 2.0f, 1.97f};
  d.upperBias = glm::vec3(0.99f) - d.upperScale;
  const glm::vec3 lerpMin(0.0f, 0.35f, 0.35f), lerpMax(1.0f, 0.7f, 0.6f);
  d.lerpScale = glm::vec3(1.0f) / (lerpMax - lerpMin);
  d.lerpBias = lerpMin / (lerpMin - lerpMax);
  d.curve1Scale = {1.95f, 2.0f, 2.0f};
  d.curve1Bias = glm::vec3(0.99f, 0.99f, 1.0f) - d.curve1Scale;

  IndirectApproxParams& i = f.indirect;
  i.zh0RSlope = 3.2f;
  i.zh0Ramp = {3.0f, 2.7f};
  i.zh0Scale = {0.061659f, 0.00991683f, 0.003783f};
  i.zh0Bias = {0.868938f, 0.885506f, 0.885400f};
  i.zh1Ramp = 2.7f;
  i.zh1LowerScale = {0.197573092f, 0.0117447875f, 0.0040980375f};
  i.zh1LowerBias = {0.7672169f, 1.009236f, 1.017741f};
  i.zh1Upper = {1.018366f, 1.022107f, 1.022232f};
  return f;
}

float normalisedRadius(float curvature) {
  const float c = std::isnan(curvature) ? 0.0f : sat(curvature);
  return (1.0f / (c * (0.5f - 0.0625f) + 0.0625f) - 2.0f) / (16.0f - 2.0f);
}

glm::vec3 evalDirectApprox(const SkinFit& fit, float ndotl, float curvature) {
  return evalDirectForm(fit.direct, cleanUnit(ndotl, 0.0f) * 0.5f + 0.5f, normalisedRadius(curvature));
}

ZonalApprox evalIndirectApprox(const SkinFit& fit, float curvature) {
  return evalIndirectForm(fit.indirect, normalisedRadius(curvature));
}

// ---- The seed, verbatim (HLSL mad/lerp/saturate spelled out). ----

glm::vec3 evalDirectSeedVerbatim(float NdotL, float curvature) {
  NdotL = cleanUnit(NdotL, 0.0f) * 0.5f + 0.5f;
  const float curva = normalisedRadius(curvature);
  const float oneMinusCurva = 1.0f - curva;
  glm::vec3 curve0;
  {
    const glm::vec3 rangeMin(0.0f, 0.3f, 0.3f);
    const glm::vec3 rangeMax(1.0f, 0.7f, 0.7f);
    const glm::vec3 offset(0.0f, 0.06f, 0.06f);
    const glm::vec3 t =
        sat(NdotL * (1.0f / (rangeMax - rangeMin)) + (offset + rangeMin) / (rangeMin - rangeMax));
    glm::vec3 lowerLine = (t * t) * glm::vec3(0.65f, 0.5f, 0.9f);
    lowerLine.r += 0.045f;
    lowerLine.b *= t.b;
    const glm::vec3 m(1.75f, 2.0f, 1.97f);
    glm::vec3 upperLine = NdotL * m + (glm::vec3(0.99f) - m);
    upperLine = sat(upperLine);
    const glm::vec3 lerpMin(0.0f, 0.35f, 0.35f);
    const glm::vec3 lerpMax(1.0f, 0.7f, 0.6f);
    const glm::vec3 lerpT =
        sat(NdotL * (1.0f / (lerpMax - lerpMin)) + lerpMin / (lerpMin - lerpMax));
    curve0 = glm::mix(lowerLine, upperLine, lerpT * lerpT);
  }
  glm::vec3 curve1;
  {
    const glm::vec3 m(1.95f, 2.0f, 2.0f);
    const glm::vec3 upperLine = NdotL * m + (glm::vec3(0.99f, 0.99f, 1.0f) - m);
    curve1 = sat(upperLine);
  }
  const float oneMinusCurva2 = oneMinusCurva * oneMinusCurva;
  return glm::mix(curve0, curve1, oneMinusCurva2 * (-1.0f * oneMinusCurva2) + 1.0f);
}

ZonalApprox evalIndirectSeedVerbatim(float curvature) {
  const float curva = normalisedRadius(curvature);
  const float oneMinusCurva = 1.0f - curva;
  ZonalApprox out;
  {
    glm::vec2 remappedCurva =
        glm::vec2(1.0f) - glm::clamp(curva * glm::vec2(3.0f, 2.7f), 0.0f, 1.0f);
    remappedCurva *= remappedCurva;
    remappedCurva *= remappedCurva;
    const glm::vec3 multiplier(1.0f / (curva * 3.2f + 0.4f), remappedCurva.x, remappedCurva.y);
    out.zh0 = multiplier * glm::vec3(0.061659f, 0.00991683f, 0.003783f) +
              glm::vec3(0.868938f, 0.885506f, 0.885400f);
  }
  {
    const float remappedCurva = 1.0f - sat(curva * 2.7f);
    const glm::vec3 lowerLine =
        glm::vec3(0.197573092f, 0.0117447875f, 0.0040980375f) *
            (1.0f - remappedCurva * remappedCurva * remappedCurva) +
        glm::vec3(0.7672169f, 1.009236f, 1.017741f);
    const glm::vec3 upperLine(1.018366f, 1.022107f, 1.022232f);
    out.zh1 = glm::mix(upperLine, lowerLine, oneMinusCurva * oneMinusCurva);
  }
  return out;
}

}  // namespace glim::cook::skin
