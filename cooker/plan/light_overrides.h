// Light for content that brings none (docs/bake.md "Light"): --sky and --sun replace the
// scene's sky and sun, and a scene with no light at all is baked under a documented default
// sky (with a warning) instead of into a black lightmap. Called by glimcook's commands
// between the import and the plan, so the plan, the bake and the level all see the result.
#pragma once

#include <string>
#include <vector>

#include "cooker/import/scene.h"
#include "cooker/plan/bake_options.h"
#include "platform/result.h"

namespace glim::cook {

// The default sky of a scene without light: constant linear radiance 0.5 from every direction
// (π/2 of irradiance on open ground, the sample level's sky).
constexpr float kDefaultSkyRadiance = 0.5f;
// --sun's default colour and intensity (irradiance), the sample level's sun: about 8x the
// default sky's irradiance on open ground.
constexpr float kDefaultSunIntensity = 12.0f;

// Syntax checks for the option table (no file access): "" when fine, else what is allowed.
std::string checkSkyOption(const std::string& value);
std::string checkSunOption(const std::string& value);

// Applies options.sky / options.sun to `scene` (an image is read through OpenImageIO; its
// errors name the file) and, when the scene then has no light at all, the default sky;
// `warnings` receives a sentence for each change.
Status applyLightOverrides(Scene& scene, const BakeOptions& options, std::vector<std::string>& warnings);

}  // namespace glim::cook
