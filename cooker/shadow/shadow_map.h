// The whole-level shadow map: an orthographic depth map seen from the directional
// light, fitted to the bounds of the static (shadow-casting) geometry, rendered by a
// CPU rasteriser (docs/static-shadow.md says why not rays or GL). Each texel keeps the
// nearest occluder depth along the light plus a slope-scaled bias, so a lookup is one
// binary compare, no PCF. Deterministic whatever the thread count.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"
#include "platform/result.h"

namespace glim::cook {

struct ShadowMapOptions {
  int resolution = 8192;        // texels per side (square map)
  // Depth bias added to every rasterised depth (as glPolygonOffset does): constantBias
  // shadow-map texels' worth of metres, plus slopeBias × the triangle's depth change over
  // one texel in u plus in v (the most a lookup half a texel off can see), at most maxSlopeBias texels.
  float constantBias = 1.0f;
  float slopeBias = 1.0f;
  float maxSlopeBias = 64.0f;
  int threads = 0;              // 0 = all cores
};

struct ShadowMap {
  int size = 0;
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the direction light travels, unit
  glm::vec3 right{1.0f, 0.0f, 0.0f};       // light-space u axis (world)
  glm::vec3 up{0.0f, 0.0f, 1.0f};          // light-space v axis (world)
  glm::vec2 origin{0.0f};   // light-space (u, v) of the map's corner, metres
  float texelSize = 1.0f;   // metres per texel
  float depthOrigin = 0.0f; // dot(world, direction) of depth 0
  // Biased nearest occluder depth per texel (metres from depthOrigin), row-major, v down the rows;
  // +infinity where nothing casts.
  std::vector<float> depth;
  size_t rasterisedTriangles = 0;

  static constexpr float kNothing = std::numeric_limits<float>::infinity();

  // Light-space texel coordinates (continuous: texel i spans [i, i+1)) and depth of a world point.
  glm::vec3 project(const glm::vec3& world) const;
  // 1 if the point is lit (nothing nearer the light at its texel), 0 if shadowed.
  float lit(const glm::vec3& world) const;
};

// Renders the shadow map of the scene's static instances for light travelling along
// `direction`. Errors (named after the scene file): no static geometry, bad resolution, zero direction.
Result<ShadowMap> renderShadowMap(const Scene& scene, const glm::vec3& direction, const ShadowMapOptions& options);

// The sun's shadow map: renderShadowMap along Scene::sun()->direction; an error if there is no sun.
Result<ShadowMap> renderSunShadowMap(const Scene& scene, const ShadowMapOptions& options);

// --dump: the depth map downscaled to at most maxSize per side (the nearest depth of each
// block, grey: near = bright, nothing cast = black), as an 8-bit PNG.
Status writeShadowMapPng(const std::string& path, const ShadowMap& map, int maxSize = 1024);

}  // namespace glim::cook
