// Direct light from the analytic lights at bake points, with visibility by shadow rays.
//   sun (directional): E = colour·intensity·max(0, n·l), l = −direction; intensity is
//     the irradiance on a surface facing the light (docs/gltf-conventions.md);
//   point/spot: KHR_lights_punctual intensity in candela, inverse-square falloff with
//     the extension's recommended range window, spot cone smoothstep.
// The sun's direct term is computed at run time (shadowed by the DF static shadow), so
// the bake uses it only as a source of bounce light; point/spot lights are static and
// their direct term goes into the lightmap (analytic, as a projected delta direction).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "runtime/math/sh.h"

namespace glim::cook {

struct LightSample {
  glm::vec3 direction{0.0f};  // unit, from the point towards the light
  glm::vec3 irradiance{0.0f}; // on a surface facing the light (no cosine), 0 if occluded
};

// Per point: which lights reach it. `sun` selects the directional light, `local` the point/spot ones.
std::vector<std::vector<LightSample>> sampleLights(const Scene& scene, const RadianceCapture& visibility,
                                                   const std::vector<CapturePoint>& points, bool sun, bool local,
                                                   float normalOffset, int threads);

// Irradiance along n from a set of samples (cosine-weighted).
glm::vec3 irradianceFrom(const std::vector<LightSample>& samples, const glm::vec3& n);

// SH L1 of the incoming radiance of the samples (each a delta in its direction).
math::Sh1Rgb shFrom(const std::vector<LightSample>& samples);

}  // namespace glim::cook
