// One lightmap bake without the bake driver, for the radiosity tests: the atlas, the texels (back
// faces invalidated), the passes, and the accumulated irradiance per page.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "cooker/atlas/atlas.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/radiosity/radiosity.h"
#include "cooker/texels/texels.h"

namespace glim::test {

struct BakedLightmap {
  cook::AtlasLayout atlas;
  cook::TexelSet texels;
  cook::LightmapLighting lighting;
  std::vector<std::vector<glm::vec3>> irradiance;
};

// Makes the backend that captures the lightmap texels from the Embree capture (which keeps the
// back-face test and the shadow rays); empty = Embree itself.
using CaptureBackendFactory = std::function<std::unique_ptr<cook::RadianceCapture>(const cook::RadianceCapture& rays)>;

inline BakedLightmap bakeLightmapOf(const cook::Scene& s, float texelsPerMeter, const cook::RadiosityOptions& ro,
                                    const cook::EmbreeSceneOptions& eo = {}, const CaptureBackendFactory& backend = {}) {
  BakedLightmap b;
  cook::AtlasOptions ao;
  ao.texelsPerMeter = texelsPerMeter;
  auto atlas = cook::packAtlas(s, ao);
  EXPECT_TRUE(atlas.ok()) << atlas.message();
  if (!atlas.ok()) return b;
  b.atlas = *atlas;
  b.texels = cook::rasterizeTexels(s, b.atlas);
  auto capture = cook::makeEmbreeCapture(s, eo);
  EXPECT_TRUE(capture.ok()) << capture.message();
  if (!capture.ok()) return b;
  cook::invalidateBackFacingTexels(b.texels, **capture, {});
  std::unique_ptr<cook::RadianceCapture> other = backend ? backend(**capture) : nullptr;
  if (backend && !other) return b;
  b.lighting = cook::bakeLightmap(s, b.atlas, b.texels, other ? *other : **capture, ro);
  b.irradiance = cook::accumulatedIrradiance(b.lighting, b.texels);
  return b;
}

}  // namespace glim::test
