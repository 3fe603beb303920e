#include "runtime/render/draw_key.h"

namespace glim::render {

uint32_t materialKeyBits(const format::Material* m, size_t textureCount) {
  if (!m) return 0;
  auto has = [&](format::TextureSlot s) { return m->slots[s].texture < textureCount; };
  uint32_t bits = 0;
  if (has(format::kSlotBaseColor)) bits |= gfx::kKeyBaseColorTex;
  if (has(format::kSlotMetallicRoughness)) bits |= gfx::kKeyMetalRoughTex;
  if (has(format::kSlotNormal)) bits |= gfx::kKeyNormalTex;
  if (has(format::kSlotOcclusion)) bits |= gfx::kKeyOcclusionTex;
  if (has(format::kSlotEmissive)) bits |= gfx::kKeyEmissiveTex;
  if (m->alphaMode == format::AlphaMode::Mask) bits |= gfx::kKeyAlphaMask;
  if (m->flags & format::kMatSkin) bits |= gfx::kKeySkin;
  return bits;
}

gfx::ShaderKey drawKey(const DrawInputs& in) {
  uint32_t bits = in.materialBits;
  if (in.lightmapped) {
    bits |= gfx::kKeyLightmap;
    bits &= ~uint32_t(gfx::kKeyOcclusionTex);  // the lightmap holds the occlusion
  } else if (in.probes) {
    bits |= gfx::kKeyProbe;
  }
  if (in.sun) {
    bits |= gfx::kKeySun;
    if ((in.lightmapped && in.dfShadow) || (!in.lightmapped && in.probes)) bits |= gfx::kKeyStaticShadow;
    if (in.dynamicShadow && in.withinShadowDistance) {
      bits |= in.esm ? gfx::kKeyShadowEsm : gfx::kKeyShadowHard;
      if (in.packedShadow) bits |= gfx::kKeyShadowPacked;
    }
  }
  if (in.environment) bits |= gfx::kKeyEnvironment;
  if ((bits & gfx::kKeyNormalTex) && !in.tangents) bits &= ~uint32_t(gfx::kKeyNormalTex);
  if ((bits & gfx::kKeySkin) && in.skinLut) bits |= gfx::kKeySkinLut;
  if (!(bits & (gfx::kKeyLightmap | gfx::kKeyProbe))) bits &= ~uint32_t(gfx::kKeyStaticShadow);
  return trimToBudget(gfx::ShaderKey{bits}, in.samplerBudget);
}

bool staticOnlyDraw(const DrawInputs& in) { return in.sun && in.dynamicShadow && !in.withinShadowDistance; }

gfx::ShaderKey casterKey(const format::Material* m, size_t textureCount, bool esm, bool packedShadow) {
  uint32_t bits = gfx::kKeyDepthOnly | (esm ? gfx::kKeyShadowEsm : gfx::kKeyShadowHard) |
                  (packedShadow ? gfx::kKeyShadowPacked : 0u);
  if (m && m->alphaMode == format::AlphaMode::Mask) {
    bits |= gfx::kKeyAlphaMask;
    if (m->slots[format::kSlotBaseColor].texture < textureCount) bits |= gfx::kKeyBaseColorTex;
  }
  return gfx::ShaderKey{bits};
}

gfx::ShaderKey trimToBudget(gfx::ShaderKey key, int budget) {
  const uint32_t order[] = {gfx::kKeySkinLut, gfx::kKeyOcclusionTex, gfx::kKeyEmissiveTex, gfx::kKeyMetalRoughTex,
                            gfx::kKeyNormalTex, gfx::kKeyEnvironment};
  for (uint32_t f : order) {
    if (gfx::keySamplerCount(key) <= budget) break;
    key.bits &= ~f;
  }
  return key;
}

}  // namespace glim::render
