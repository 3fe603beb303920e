// The dynamic shadow map (docs/renderer.md, "The dynamic shadow map"): its
// storage, the caster pass and, for ESM, the separable log-space blur.
#pragma once

#include "platform/result.h"
#include "runtime/gfx/gl_objects.h"
#include "runtime/gfx/program.h"
#include "runtime/gfx/state_cache.h"
#include "runtime/quality/shadow_tier.h"
#include "runtime/render/renderer.h"
#include "runtime/render/scene.h"

namespace glim::render {

struct ShadowMap {
  int size = 0;  // 0: no dynamic shadow
  bool esm = false, packed = false;
  float esmExponent = 0.0f;
  gfx::Texture texture[2];  // ESM blurs 0 -> 1 -> 0
  gfx::Framebuffer framebuffer[2];
  gfx::Renderbuffer depth;  // colour storages' depth buffer (target 0)
};

// The map of the tier (none for StaticOnly or a level without a sun); errors
// where the device cannot render to the storage.
Result<ShadowMap> createShadowMap(const quality::TierChoice& tier, bool sun, gfx::FeatureLevel level,
                                  const platform::DeviceCaps& caps);

// Draws the casters inside `projection`'s box into map 0 and, for ESM, blurs it.
// `draws` counts the caster draws.
Status renderShadowMap(const ShadowMap& map, const ShadowProjection& projection, const Scene& scene,
                       gfx::ProgramCache& programs, gfx::StateCache& cache, int& draws,
                       const PassObserver& observer);

}  // namespace glim::render
