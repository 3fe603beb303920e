// render::drawKey and its helpers without GL: the permutation of a draw from what
// its instance, primitive, material, level and tier are. Every combination of the
// inputs gives a key gfx::keyProblem accepts on both feature levels.
#include <gtest/gtest.h>

#include "runtime/gfx/shader_key.h"
#include "runtime/render/draw_key.h"

namespace glim::render {
namespace {

using namespace gfx;

DrawInputs lightmappedInSun() {
  DrawInputs in;
  in.lightmapped = true;
  in.probes = true;
  in.sun = true;
  in.dfShadow = true;
  in.dynamicShadow = true;
  in.withinShadowDistance = true;
  in.esm = true;
  in.environment = true;
  in.tangents = true;
  return in;
}

format::Material texturedMaterial() {
  format::Material m;
  for (uint32_t s = 0; s < format::kSlotCount; ++s) m.slots[s].texture = s;
  return m;
}

TEST(DrawKey, LightmappedStaticInTheSunWithEsm) {
  const ShaderKey key = drawKey(lightmappedInSun());
  EXPECT_EQ(key.bits, uint32_t(kKeyLightmap | kKeyStaticShadow | kKeySun | kKeyShadowEsm | kKeyEnvironment))
      << describeKey(key);
}

TEST(DrawKey, ProbeLitBeyondTheShadowDistanceTakesTheStaticOnlyPermutation) {
  DrawInputs in = lightmappedInSun();
  in.lightmapped = false;
  in.withinShadowDistance = false;
  EXPECT_EQ(drawKey(in).bits, uint32_t(kKeyProbe | kKeyStaticShadow | kKeySun | kKeyEnvironment));
  EXPECT_TRUE(staticOnlyDraw(in));
  in.withinShadowDistance = true;
  EXPECT_FALSE(staticOnlyDraw(in));
  in.withinShadowDistance = false;
  in.dynamicShadow = false;  // the static tier: no draw counts as static-only
  EXPECT_FALSE(staticOnlyDraw(in));
}

TEST(DrawKey, HardAndPackedStorage) {
  DrawInputs in = lightmappedInSun();
  in.esm = false;
  in.packedShadow = true;
  EXPECT_TRUE(drawKey(in).has(kKeyShadowHard));
  EXPECT_TRUE(drawKey(in).has(kKeyShadowPacked));
  EXPECT_FALSE(drawKey(in).has(kKeyShadowEsm));
}

TEST(DrawKey, StaticShadowNeedsALightmapWithTheDfOrProbes) {
  DrawInputs in = lightmappedInSun();
  in.dfShadow = false;
  EXPECT_FALSE(drawKey(in).has(kKeyStaticShadow));
  in.lightmapped = false;
  in.probes = false;  // neither lightmap nor probes: unlit by indirect light, no static shadow
  const ShaderKey key = drawKey(in);
  EXPECT_FALSE(key.has(kKeyStaticShadow));
  EXPECT_FALSE(key.has(kKeyProbe) || key.has(kKeyLightmap));
  in.sun = false;  // no sun: neither shadow kind
  EXPECT_FALSE(drawKey(in).has(kKeyShadowEsm));
  EXPECT_FALSE(drawKey(in).has(kKeySun));
}

TEST(DrawKey, MaterialBitsFollowTheLevelsTextures) {
  const format::Material m = texturedMaterial();
  EXPECT_EQ(materialKeyBits(&m, format::kSlotCount),
            uint32_t(kKeyBaseColorTex | kKeyMetalRoughTex | kKeyNormalTex | kKeyOcclusionTex | kKeyEmissiveTex));
  // A slot whose texture index is past the level's textures counts for nothing.
  EXPECT_EQ(materialKeyBits(&m, 2), uint32_t(kKeyBaseColorTex | kKeyMetalRoughTex));
  EXPECT_EQ(materialKeyBits(nullptr, 10), 0u);
  format::Material masked;
  masked.alphaMode = format::AlphaMode::Mask;
  masked.flags = format::kMatSkin;
  EXPECT_EQ(materialKeyBits(&masked, 0), uint32_t(kKeyAlphaMask | kKeySkin));
}

TEST(DrawKey, TheLightmapDropsTheOcclusionTextureAndNormalMapsNeedTangents) {
  const format::Material m = texturedMaterial();
  DrawInputs in = lightmappedInSun();
  in.materialBits = materialKeyBits(&m, format::kSlotCount);
  EXPECT_FALSE(drawKey(in).has(kKeyOcclusionTex));
  EXPECT_TRUE(drawKey(in).has(kKeyNormalTex));
  in.tangents = false;
  EXPECT_FALSE(drawKey(in).has(kKeyNormalTex));
  in.lightmapped = false;  // probe-lit keeps its occlusion texture
  EXPECT_TRUE(drawKey(in).has(kKeyOcclusionTex));
}

TEST(DrawKey, SkinLutOnlyForSkinWhereAsked) {
  DrawInputs in = lightmappedInSun();
  in.skinLut = true;
  EXPECT_FALSE(drawKey(in).has(kKeySkinLut));
  in.materialBits = kKeySkin;
  EXPECT_TRUE(drawKey(in).has(kKeySkinLut));
  in.skinLut = false;
  EXPECT_FALSE(drawKey(in).has(kKeySkinLut));
}

TEST(DrawKey, TrimsToTheBudgetInTheDocumentedOrder) {
  // Lightmapped skin with every texture, the LUT, the environment and a dynamic shadow:
  // 9 samplers, so GLES2 drops the skin LUT first (then occlusion, emissive, ...).
  const format::Material m = texturedMaterial();
  DrawInputs in = lightmappedInSun();
  in.materialBits = materialKeyBits(&m, format::kSlotCount) | kKeySkin;
  in.skinLut = true;
  in.samplerBudget = 16;
  const ShaderKey full = drawKey(in);
  EXPECT_TRUE(full.has(kKeySkinLut) && full.has(kKeyEmissiveTex)) << describeKey(full);
  ASSERT_EQ(keySamplerCount(full), 9);
  in.samplerBudget = 8;
  const ShaderKey trimmed = drawKey(in);
  EXPECT_LE(keySamplerCount(trimmed), 8);
  EXPECT_FALSE(trimmed.has(kKeySkinLut));
  EXPECT_TRUE(trimmed.has(kKeyBaseColorTex) && trimmed.has(kKeyEnvironment) && trimmed.has(kKeyEmissiveTex))
      << describeKey(trimmed);
  // Down to 5: the LUT, emissive, metallic-roughness and normal go, in that order.
  const ShaderKey five = trimToBudget(full, 5);
  EXPECT_EQ(five.bits, full.bits & ~uint32_t(kKeySkinLut | kKeyEmissiveTex | kKeyMetalRoughTex | kKeyNormalTex))
      << describeKey(five);
  // trimToBudget alone: drops only as much as it must, in order.
  ShaderKey k{full.bits};
  const ShaderKey one = trimToBudget(k, keySamplerCount(full) - 1);
  EXPECT_EQ(one.bits, full.bits & ~uint32_t(kKeySkinLut));
  EXPECT_EQ(trimToBudget(full, 16).bits, full.bits);
}

TEST(DrawKey, CasterKeys) {
  EXPECT_EQ(casterKey(nullptr, 0, true, false).bits, uint32_t(kKeyDepthOnly | kKeyShadowEsm));
  EXPECT_EQ(casterKey(nullptr, 0, false, true).bits, uint32_t(kKeyDepthOnly | kKeyShadowHard | kKeyShadowPacked));
  format::Material masked = texturedMaterial();
  masked.alphaMode = format::AlphaMode::Mask;
  EXPECT_EQ(casterKey(&masked, format::kSlotCount, false, false).bits,
            uint32_t(kKeyDepthOnly | kKeyShadowHard | kKeyAlphaMask | kKeyBaseColorTex));
  EXPECT_EQ(casterKey(&masked, 0, false, false).bits, uint32_t(kKeyDepthOnly | kKeyShadowHard | kKeyAlphaMask));
  for (bool esm : {false, true})
    for (bool packed : {false, true}) {
      EXPECT_EQ(keyProblem(casterKey(&masked, format::kSlotCount, esm, packed), FeatureLevel::Gles2), "");
      EXPECT_EQ(keyProblem(casterKey(nullptr, 0, esm, packed), FeatureLevel::Gles2), "");
    }
}

// Every combination of the boolean inputs, with a few materials, on both budgets:
// the key is one the renderer can compile (keyProblem accepts it).
TEST(DrawKey, EveryInputCombinationGivesAValidKey) {
  const format::Material textured = texturedMaterial();
  format::Material skinMasked = textured;
  skinMasked.alphaMode = format::AlphaMode::Mask;
  skinMasked.flags = format::kMatSkin;
  const uint32_t materials[] = {0u, materialKeyBits(&textured, format::kSlotCount),
                                materialKeyBits(&skinMasked, format::kSlotCount), uint32_t(kKeySkin)};
  int checked = 0;
  for (FeatureLevel level : {FeatureLevel::Gles2, FeatureLevel::Gl3})
    for (uint32_t material : materials)
      for (uint32_t b = 0; b < (1u << 12); ++b) {
        DrawInputs in;
        in.materialBits = material;
        in.lightmapped = b & 1u;
        in.probes = b & 2u;
        in.sun = b & 4u;
        in.dfShadow = b & 8u;
        in.dynamicShadow = b & 16u;
        in.withinShadowDistance = b & 32u;
        in.esm = b & 64u;
        in.packedShadow = b & 128u;
        in.environment = b & 256u;
        in.tangents = b & 512u;
        in.skinLut = b & 1024u;
        in.samplerBudget = b & 2048u ? fragmentSamplerBudget(level) : 8;
        const ShaderKey key = drawKey(in);
        ASSERT_EQ(keyProblem(key, level), "") << describeKey(key) << " inputs " << b;
        ASSERT_LE(keySamplerCount(key), in.samplerBudget);
        ++checked;
      }
  EXPECT_EQ(checked, 2 * 4 * 4096);
}

}  // namespace
}  // namespace glim::render
