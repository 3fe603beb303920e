// Sky radiance in a direction, as scene extras.glim.sky defines it
// (docs/gltf-conventions.md): constant; gradient (linear in the direction's
// height d.y from horizon to zenith above, from horizon to ground below); or an
// equirectangular image (+Y up, u = 0.5 + atan2(d.x, -d.z)/2π, v = acos(d.y)/π) × scale.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook {

inline glm::vec3 skyRadiance(const Sky& sky, const glm::vec3& d) {
  switch (sky.type) {
    case SkyType::None: return glm::vec3(0.0f);
    case SkyType::Constant: return sky.radiance;
    case SkyType::Gradient:
      return d.y >= 0.0f ? glm::mix(sky.horizon, sky.zenith, std::min(d.y, 1.0f))
                         : glm::mix(sky.horizon, sky.ground, std::min(-d.y, 1.0f));
    case SkyType::Image: {
      if (sky.imageWidth <= 0 || sky.imageHeight <= 0 ||
          sky.imageRgb.size() < size_t(sky.imageWidth) * size_t(sky.imageHeight) * 3)
        return glm::vec3(0.0f);
      const float pi = 3.14159265358979f;
      float u = 0.5f + std::atan2(d.x, -d.z) / (2.0f * pi);
      float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / pi;
      int x = std::clamp(int(u * float(sky.imageWidth)), 0, sky.imageWidth - 1);
      int y = std::clamp(int(v * float(sky.imageHeight)), 0, sky.imageHeight - 1);
      const float* p = &sky.imageRgb[(size_t(y) * size_t(sky.imageWidth) + size_t(x)) * 3];
      return glm::vec3(p[0], p[1], p[2]) * sky.scale;
    }
  }
  return glm::vec3(0.0f);
}

}  // namespace glim::cook
