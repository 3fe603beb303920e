// The sky environment of a cooked level: cook::Sky -> format::Environment, the
// sky prefiltered with the GGX lobe for a ladder of roughness values, stored
// octahedral and RGBM8 (docs/format.md, ENVM; the runtime lookup is
// runtime/math/environment.h).
//
// Level k holds, for each texel direction n, the split-sum prefiltered radiance
// (Karis 2013, n = v = r):
//   P_k(n) = ∫ L_sky(l) D(h; alpha_k) (n·l)+ dl / ∫ D(h; alpha_k) (n·l)+ dl,
//   h = normalize(n + l), alpha_k = roughness_k^2,
// estimated with GGX importance sampling of h from a fixed Hammersley set (the
// same for every texel, so the result is deterministic), weighted by n·l as
// Karis does. Level 0 (roughness 0, a mirror) is the sky itself averaged over
// each texel's footprint (supersamples x supersamples points).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "cooker/import/scene.h"
#include "platform/result.h"
#include "runtime/format/level.h"

namespace glim::envmap {

struct EnvironmentOptions {
  uint32_t size = 32;  // texels per side of a level: power of two in [4, 256]
  std::vector<float> roughness = {0.0f, 0.2f, 0.4f, 0.6f, 0.8f, 1.0f};  // ascending from 0, at most 8
  uint32_t ggxSamples = 2048;  // importance samples per texel of each level above 0
  uint32_t supersamples = 4;   // per side of a level-0 texel
  int threads = 0;             // 0: all cores; the output does not depend on it
  // Levels to compute (empty: all); the others stay black. The metals' captures compute only
  // the levels their materials' roughness reads.
  std::vector<uint8_t> levelNeeded;
};

// Checks the options; the message names the option.
Status validateEnvironmentOptions(const EnvironmentOptions& options);

// Prefiltered radiance of every texel of every level (float RGB, level 0 first,
// row-major, S*S*L entries): the values before RGBM quantisation.
Result<std::vector<glm::vec3>> prefilterSkyRadiance(const cook::Sky& sky, const EnvironmentOptions& options);

// The stored environment: the radiance above encoded RGBM8 with the smallest
// power-of-two range that holds its maximum (at least 1).
Result<format::Environment> prefilterSky(const cook::Sky& sky, const EnvironmentOptions& options);

// The same levels of any environment given as radiance per direction (the radiosity's captured
// environments for metals, cooker/radiosity/metal_environment.h): one estimator for both.
using RadianceOfDirection = std::function<glm::vec3(const glm::vec3& direction)>;
// A delta light in the environment (the sun, a point light seen from the capture): the
// irradiance it gives a surface facing it, from `direction` (unit, towards the light). Level 0
// holds it as irradiance / solid angle in the texel it falls in; the other levels add the
// estimator's limit for a delta, ∝ (n·l)·D(h) with h = normalize(n + l), widened to at least two
// texels (alpha ≥ 2/size) and normalised so that its texels hold E (Σ P·Ω = E).
struct DeltaLight {
  glm::vec3 direction{0.0f, 1.0f, 0.0f};
  glm::vec3 irradiance{0.0f};
};
// An empty `source` is black: the deltas alone.
Result<std::vector<glm::vec3>> prefilterRadiance(const RadianceOfDirection& source, const EnvironmentOptions& options,
                                                 const std::vector<DeltaLight>& deltas = {});

// Prefiltered radiance (prefilterSkyRadiance's layout) encoded as prefilterSky stores it.
format::Environment encodeEnvironment(const std::vector<glm::vec3>& radiance, const EnvironmentOptions& options);

// Helpers shared with the tests.
float ggxD(float nDotH, float alpha);                       // math::ggxD (runtime/math/brdf.h)
glm::vec2 hammersley(uint32_t i, uint32_t n);               // (i/n, radical inverse base 2 of i)

}  // namespace glim::envmap
