// Which shader permutation a draw uses: a pure function of what the draw's
// instance, primitive and material are and what the level and tier offer, so
// it is tested without GL (tests/render_math/draw_key_test.cpp). The bits are
// gfx::ShaderKey's (docs/renderer.md, "Permutations and the sampler budget").
#pragma once

#include <cstddef>
#include <cstdint>

#include "runtime/format/level.h"
#include "runtime/gfx/shader_key.h"

namespace glim::render {

struct DrawInputs {
  uint32_t materialBits = 0;          // materialKeyBits() of the draw's material
  bool lightmapped = false;           // lightmapped instance, its page exists, the primitive has lightmap UVs
  bool probes = false;                // the level has probe volumes
  bool sun = false;                   // the level has a directional light
  bool dfShadow = false;              // the lightmaps hold the DF static shadow
  bool dynamicShadow = false;         // the tier draws a dynamic shadow map this frame
  bool withinShadowDistance = false;  // the instance's bounds start inside the shadow distance
  bool esm = false;                   // the dynamic shadow is ESM (else hard)
  bool packedShadow = false;          // ... stored as RGBA8-packed depth
  bool environment = false;           // the level has a prefiltered environment
  bool tangents = false;              // the primitive has tangents (a normal map needs them)
  bool skinLut = false;               // the skin LUT path is asked for and the level has the LUT
  int samplerBudget = 8;              // the feature level's fragment sampler budget
};

// Texture, alpha-mask and skin bits of a material (null: the default material,
// none); a slot counts only when its texture index is below `textureCount`.
uint32_t materialKeyBits(const format::Material* material, size_t textureCount);

// The main pass's permutation of one draw.
gfx::ShaderKey drawKey(const DrawInputs& in);

// True where the draw is beyond the shadow distance in a tier with a dynamic
// shadow, so it takes the static-only permutation (FrameStats::staticOnlyDraws).
bool staticOnlyDraw(const DrawInputs& in);

// The dynamic shadow map's caster permutation for a material (masked materials
// test their base colour's alpha).
gfx::ShaderKey casterKey(const format::Material* material, size_t textureCount, bool esm, bool packedShadow);

// Drops, in order, the skin LUT, occlusion, emissive, metallic-roughness, normal
// and environment terms until the key fits `budget` samplers (their factors still apply).
gfx::ShaderKey trimToBudget(gfx::ShaderKey key, int budget);

}  // namespace glim::render
