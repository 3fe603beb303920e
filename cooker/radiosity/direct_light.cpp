#include "cooker/radiosity/direct_light.h"

#include <algorithm>
#include <cmath>

namespace glim::cook {

namespace {

// Unoccluded irradiance from a point/spot light at distance vector `toLight`.
glm::vec3 localIrradiance(const PunctualLight& light, const glm::vec3& toLight) {
  float d2 = glm::dot(toLight, toLight);
  if (!(d2 > 1e-12f)) return glm::vec3(0.0f);
  float d = std::sqrt(d2);
  float window = 1.0f;
  if (light.range > 0.0f) {
    float r = d / light.range;
    window = std::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
    window *= window;
  }
  float cone = 1.0f;
  if (light.type == PunctualType::Spot) {
    float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
    float cd = glm::dot(-toLight / d, glm::normalize(light.direction));
    float t = std::clamp((cd - cosOuter) / std::max(cosInner - cosOuter, 1e-4f), 0.0f, 1.0f);
    cone = t * t * (3.0f - 2.0f * t);
  }
  return light.color * light.intensity * (window * cone / d2);
}

}  // namespace

std::vector<std::vector<LightSample>> sampleLights(const Scene& scene, const RadianceCapture& visibility,
                                                   const std::vector<CapturePoint>& points, bool sun, bool local,
                                                   float normalOffset, int threads) {
  std::vector<std::vector<LightSample>> out(points.size());
  std::vector<ShadowRay> rays;
  std::vector<std::pair<size_t, LightSample>> pending;
  for (size_t i = 0; i < points.size(); ++i) {
    const CapturePoint& p = points[i];
    glm::vec3 origin = p.position + p.normal * normalOffset;
    for (const PunctualLight& light : scene.lights) {
      LightSample s;
      float maxDistance = 1e30f;
      if (light.type == PunctualType::Directional) {
        if (!sun) continue;
        s.direction = -glm::normalize(light.direction);
        s.irradiance = light.color * light.intensity;
      } else {
        if (!local) continue;
        glm::vec3 toLight = light.position - origin;
        maxDistance = glm::length(toLight);
        if (!(maxDistance > 0.0f)) continue;
        s.direction = toLight / maxDistance;
        s.irradiance = localIrradiance(light, toLight);
      }
      if (!p.fullSphere && glm::dot(s.direction, p.normal) <= 0.0f) continue;
      if (s.irradiance == glm::vec3(0.0f)) continue;
      rays.push_back({origin, s.direction, maxDistance});
      pending.emplace_back(i, s);
    }
  }
  std::vector<uint8_t> blocked = visibility.occluded(rays, threads);
  for (size_t k = 0; k < pending.size(); ++k)
    if (!blocked[k]) out[pending[k].first].push_back(pending[k].second);
  return out;
}

glm::vec3 irradianceFrom(const std::vector<LightSample>& samples, const glm::vec3& n) {
  glm::vec3 e(0.0f);
  for (const LightSample& s : samples) e += s.irradiance * std::max(0.0f, glm::dot(n, s.direction));
  return e;
}

math::Sh1Rgb shFrom(const std::vector<LightSample>& samples) {
  math::Sh1Rgb sh;
  for (const LightSample& s : samples) {
    auto y = math::shBasis<float>(s.direction);
    for (int i = 0; i < 4; ++i) sh.c[size_t(i)] += s.irradiance * y[size_t(i)];
  }
  return sh;
}

}  // namespace glim::cook
