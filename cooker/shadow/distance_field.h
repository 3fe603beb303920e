// The distance-field static shadow per lightmap texel (docs/static-shadow.md): an S×S
// grid of points on a square perpendicular to the texel normal, centred on the texel, is
// tested against the sun; the signed distance from the centre to the nearest lit/shadow
// boundary (sub-grid: each lit/shadow neighbour pair is bisected, the boundary points are
// joined into short segments and the distance taken to the nearest) is normalised with
// math::encodeShadowDistance, quantised to 8 bits and dilated like the lighting.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"
#include "cooker/shadow/shadow_map.h"
#include "cooker/texels/texels.h"
#include "platform/result.h"

namespace glim::cook {

struct DistanceFieldOptions {
  // ShadowMap: points are looked up in the whole-level shadow map (the bake's mode).
  // Rays: each point traces a shadow ray to the sun (the reference, --static-shadow rays).
  enum class Mode { ShadowMap, Rays };
  Mode mode = Mode::ShadowMap;
  int gridSamples = 8;        // S, 4..16
  float squareSize = 0.5f;    // side of the DF square, metres; the DF saturates at half of it
  int refineSteps = 4;        // bisections of each lit/shadow neighbour pair (0 = pair midpoint)
  // Concave corners: grid points the texel cannot see along its own plane (a ray from the
  // centre to the point is blocked, i.e. the point sits inside an adjacent wall or floor)
  // are left out, so they cannot plant a boundary that is not on this surface. Costs S² rays.
  bool clipHiddenSamples = true;
  float normalOffset = 2e-3f; // metres along the normal for ray origins (rays and clipping)
  int dilationPasses = 4;     // as RadiosityOptions::dilationPasses
  int threads = 0;            // 0 = all cores
};

struct DistanceFieldStats {
  size_t texels = 0;           // valid texels baked
  size_t edgeTexels = 0;       // texels with a boundary inside their square
  uint64_t lookups = 0;        // shadow-map lookups
  uint64_t rays = 0;           // rays traced (reference mode, clipping)
  uint64_t hiddenSamples = 0;  // grid points left out by clipHiddenSamples
  double seconds = 0.0;
};

struct ShadowDistanceField {
  int pageSize = 0;
  std::vector<std::vector<uint8_t>> pages;  // [page][texel], row-major, for encodeLightmap's shadowDf
  DistanceFieldStats stats;
};

// Bakes the DF for every valid texel. The sun is Scene::sun() (map->direction when a map is
// given). Mode::ShadowMap needs `map`; Mode::Rays and clipHiddenSamples need `capture`.
// Errors name the scene file: no sun, options out of range, a missing map or capture.
Result<ShadowDistanceField> bakeShadowDistanceField(const Scene& scene, const TexelSet& texels, const ShadowMap* map,
                                                    const RadianceCapture* capture,
                                                    const DistanceFieldOptions& options);

// --dump: DIR/page<N>/shadow_df.png for every page (the 8-bit DF as grey).
Status writeShadowDfPngs(const std::string& dir, const ShadowDistanceField& df);

}  // namespace glim::cook
