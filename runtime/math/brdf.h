// The runtime's specular terms, shared by the cooker: GGX (Trowbridge-Reitz) normal
// distribution, Smith height-correlated visibility, Schlick's Fresnel, and the metallic
// workflow's split of a base colour into a diffuse albedo and a specular F0. The GLSL
// (shaders_gles2/lighting.glsl, mesh.frag) has the same formulas; the split-sum environment
// BRDF is math::envBrdfApprox (environment.h).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace glim::math {

// GGX normal distribution D(h) for alpha = roughness² (evaluated in double: narrow lobes).
inline float ggxD(float nDotH, float alpha) {
  constexpr double kPi = 3.14159265358979323846;
  const double a2 = double(alpha) * double(alpha);
  const double c = std::clamp(double(nDotH), 0.0, 1.0);
  const double d = c * c * (a2 - 1.0) + 1.0;
  return float(a2 / (kPi * d * d));
}

// Smith height-correlated visibility V = G / (4 n·l n·v) (lighting.glsl smithVisibility).
inline float smithVisibility(float nl, float nv, float a) {
  const float a2 = a * a;
  const float gv = nl * std::sqrt(nv * nv * (1.0f - a2) + a2);
  const float gl = nv * std::sqrt(nl * nl * (1.0f - a2) + a2);
  return 0.5f / std::max(gv + gl, 1e-5f);
}

inline glm::vec3 fresnelSchlick(const glm::vec3& f0, float vh) {
  const float f = std::pow(1.0f - std::clamp(vh, 0.0f, 1.0f), 5.0f);
  return f0 + (glm::vec3(1.0f) - f0) * f;
}

// Metallic workflow (mesh.frag): F0 = mix(0.04, base, metallic), diffuse albedo = base × (1 − metallic).
inline glm::vec3 specularF0(const glm::vec3& base, float metallic) { return glm::mix(glm::vec3(0.04f), base, metallic); }
inline glm::vec3 diffuseAlbedo(const glm::vec3& base, float metallic) { return base * (1.0f - metallic); }

// The direction a prefiltered environment is best read along for a GGX lobe (Lagarde & de
// Rousiers, "Moving Frostbite to PBR", 2014): the mirror direction r for a smooth surface,
// bent towards the normal n as the lobe widens (alpha = roughness²), n itself at roughness 1,
// where the split-sum lookup then returns the cosine-weighted average about n, i.e. E(n)/π.
inline glm::vec3 specularDominantDirection(const glm::vec3& n, const glm::vec3& r, float roughness) {
  const float a = roughness * roughness;
  const float s = 1.0f - a;
  const float lerp = s * (std::sqrt(s) + a);
  const glm::vec3 d = glm::mix(n, r, lerp);
  const float len = glm::length(d);
  return len > 0.0f ? d / len : n;
}

}  // namespace glim::math
