// The automatic exposure (docs/renderer.md, "Shading"): a white Lambertian
// surface facing the sun under the open sky reaches 1.0 before the tone curve.
#pragma once

#include <glm/glm.hpp>

#include "runtime/format/level.h"

namespace glim::render {

// pi x the mean luma of the environment's roughest level: the irradiance of the
// open sky, the reference of the sky-specular occlusion. 1 for an empty image.
float skyIrradianceLuma(const format::Environment& environment);

// Exposure multiplying linear radiance: pi / (sun luma + sky irradiance luma);
// a level with neither uses its brightest lightmap luma (lumaMax x pi).
float autoExposure(bool sun, const glm::vec3& sunRadiance, float skyIrradianceLuma, float lumaMax);

}  // namespace glim::render
