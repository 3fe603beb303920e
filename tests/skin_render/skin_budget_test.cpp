// The skin permutations against the GLES2 budget of 8 fragment samplers: the
// texture-free skin permutation fits with every texture and the worst shadow
// tier (lightmap + static shadow + ESM or hard dynamic shadow); the LUT
// permutation links where a sampler is left (static-only tier) and is over
// budget, refused by the program cache, where not (the renderer then drops the
// LUT first, render::trimToBudget in runtime/render/draw_key.h).
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "platform/context.h"
#include "platform/gl.h"
#include "runtime/gfx/program.h"
#include "runtime/gfx/shader_key.h"

namespace glim {
namespace {

using namespace gfx;

constexpr uint32_t kAllTextures = kKeyBaseColorTex | kKeyMetalRoughTex | kKeyNormalTex | kKeyEmissiveTex | kKeyEnvironment;
constexpr uint32_t kLightmapped = kKeySkin | kKeySun | kKeyLightmap | kKeyStaticShadow | kAllTextures;

TEST(SkinBudget, EverySkinKeyFitsAndTheLutIsValidExactlyWhereASamplerIsLeft) {
  int skinKeys = 0, lutFits = 0, lutOver = 0, worst = 0;
  for (ShaderKey k : allValidKeys(FeatureLevel::Gles2)) {
    if (!k.has(kKeySkin) || k.has(kKeySkinLut)) continue;
    ++skinKeys;
    const int n = keySamplerCount(k);
    worst = std::max(worst, n);
    EXPECT_LE(n, 8) << describeKey(k);
    const ShaderKey lut{k.bits | kKeySkinLut};
    // The LUT is the sun's term: without a sun its sampler is not live (not counted, not declared active).
    const int lutCount = keySamplerCount(lut);
    EXPECT_EQ(lutCount, n + (k.has(kKeySun) ? 1 : 0)) << describeKey(lut);
    const bool fits = lutCount <= 8;
    EXPECT_EQ(keyProblem(lut, FeatureLevel::Gles2).empty(), fits) << describeKey(lut);
    (fits ? lutFits : lutOver)++;
  }
  EXPECT_GT(skinKeys, 0);
  EXPECT_EQ(worst, 8);  // lightmap (2) + dynamic shadow + 4 material textures + environment
  EXPECT_GT(lutFits, 0);
  EXPECT_GT(lutOver, 0);
  // GL3's budget of 16 takes every skin key with the LUT.
  for (ShaderKey k : allValidKeys(FeatureLevel::Gl3)) {
    if (k.has(kKeySkin) && !k.has(kKeySkinLut)) {
      EXPECT_TRUE(keyProblem(ShaderKey{k.bits | kKeySkinLut}, FeatureLevel::Gl3).empty()) << describeKey(k);
    }
  }
}

class SkinPrograms : public testing::TestWithParam<platform::Api> {
 protected:
  void SetUp() override {
    auto created = platform::createHeadlessContext(GetParam(), platform::ContextOptions{});
    if (!created) GTEST_SKIP() << "no " << platform::apiName(GetParam()) << " context: " << created.message();
    context_ = std::move(created).value();
    while (glGetError() != GL_NO_ERROR) {
    }
  }
  FeatureLevel level() const { return GetParam() == platform::Api::GL3 ? FeatureLevel::Gl3 : FeatureLevel::Gles2; }
  std::unique_ptr<platform::HeadlessContext> context_;
};

TEST_P(SkinPrograms, WorstTierLinksWithinTheBudgetAndTheLutWhereThereIsRoom) {
  ProgramCache cache(level(), ShaderOptions{});
  const int budget = fragmentSamplerBudget(level());
  struct Case {
    const char* tier;
    uint32_t bits;
  };
  const Case tiers[] = {{"static+esm", kLightmapped | kKeyShadowEsm},
                        {"static+esm packed", kLightmapped | kKeyShadowEsm | kKeyShadowPacked},
                        {"static+hard", kLightmapped | kKeyShadowHard},
                        {"static+hard packed", kLightmapped | kKeyShadowHard | kKeyShadowPacked},
                        {"static", kLightmapped}};
  for (const Case& c : tiers) {
    for (uint32_t extra : {0u, uint32_t(kKeyAlphaMask)}) {
      const ShaderKey key{c.bits | extra};
      ASSERT_EQ(keyProblem(key, level()), "") << c.tier;
      auto prog = cache.get("mesh.vert", "mesh.frag", key);
      ASSERT_TRUE(prog.ok()) << c.tier << ": " << prog.message();
      EXPECT_LE((*prog)->samplerCount(), budget) << c.tier;
      EXPECT_EQ((*prog)->samplerCount(), keySamplerCount(key)) << c.tier;
      EXPECT_LT((*prog)->samplerUnit("u_skinLut"), 0) << c.tier;

      const ShaderKey lut{key.bits | kKeySkinLut};
      const bool room = keySamplerCount(lut) <= budget;
      auto lutProg = cache.get("mesh.vert", "mesh.frag", lut);
      EXPECT_EQ(lutProg.ok(), room) << c.tier << ": " << (lutProg.ok() ? "" : lutProg.message());
      if (lutProg.ok()) {
        EXPECT_GE((*lutProg)->samplerUnit("u_skinLut"), 0) << c.tier;
        EXPECT_LE((*lutProg)->samplerCount(), budget) << c.tier;
      } else {
        EXPECT_NE(lutProg.message().find("budget"), std::string::npos) << lutProg.message();
      }
      if (level() == FeatureLevel::Gles2) {
        // The static-only tier has the one sampler the LUT needs; a dynamic shadow takes it.
        const bool staticOnly = !(c.bits & (kKeyShadowEsm | kKeyShadowHard));
        EXPECT_EQ(room, staticOnly) << c.tier;
      } else {
        EXPECT_TRUE(room) << c.tier;
      }
    }
  }
  // Probe-lit skin with an occlusion map and the worst dynamic shadow still fits the LUT.
  const ShaderKey probe{kKeySkin | kKeySun | kKeyProbe | kKeyStaticShadow | kKeyShadowEsm | kKeyShadowPacked |
                        kAllTextures | kKeyOcclusionTex | kKeySkinLut};
  auto p = cache.get("mesh.vert", "mesh.frag", probe);
  ASSERT_TRUE(p.ok()) << p.message();
  EXPECT_LE((*p)->samplerCount(), budget);
  EXPECT_GE((*p)->samplerUnit("u_skinLut"), 0);
}

INSTANTIATE_TEST_SUITE_P(Apis, SkinPrograms, testing::Values(platform::Api::GLES2, platform::Api::GL3),
                         [](const testing::TestParamInfo<platform::Api>& p) {
                           return std::string(platform::apiName(p.param));
                         });

}  // namespace
}  // namespace glim
