// gfx::StateCache under the renderer: after every pass of a frame (shadow casters,
// ESM blur, sky, opaque surfaces, end of frame) the GL state read back with
// glIsEnabled / glGet equals what the pass set through the cache — the pipeline
// state, the program, the framebuffer and every texture unit the cache bound — on
// both APIs and every tier; and the cache itself: a repeated state issues no GL
// call, and invalidate() repairs state changed behind its back. Skips where no
// context can be made.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "platform/gl.h"
#include "runtime/gfx/state_cache.h"
#include "runtime/render/pass_states.h"
#include "tests/render/tier_level.h"

namespace glim::test {
namespace {

std::string describe(const gfx::PipelineState& s) {
  std::ostringstream o;
  o << "blend " << s.blend << ", depth test " << s.depthTest << ", depth write " << s.depthWrite << ", depth func 0x"
    << std::hex << s.depthFunc << ", cull " << s.cullFace << ", front 0x" << s.frontFace;
  return o.str();
}

// What differs between GL and the cache, one line each; empty when they agree.
std::vector<std::string> mismatches(const gfx::StateCache& cache) {
  std::vector<std::string> out;
  const gfx::PipelineState gl = gfx::readPipelineState();
  if (!(gl == cache.pipeline()))
    out.push_back("pipeline: GL has {" + describe(gl) + "}, the pass set {" + describe(cache.pipeline()) + "}");
  if (gfx::readCurrentProgram() != cache.program())
    out.push_back("program: GL " + std::to_string(gfx::readCurrentProgram()) + ", cache " +
                  std::to_string(cache.program()));
  if (gfx::readFramebufferBinding() != cache.framebuffer())
    out.push_back("framebuffer: GL " + std::to_string(gfx::readFramebufferBinding()) + ", cache " +
                  std::to_string(cache.framebuffer()));
  for (int unit = 0; unit < gfx::StateCache::kUnits; ++unit)
    if (cache.knowsTexture(unit) && gfx::readTextureBinding(unit) != cache.texture(unit))
      out.push_back("texture unit " + std::to_string(unit) + ": GL " + std::to_string(gfx::readTextureBinding(unit)) +
                    ", cache " + std::to_string(cache.texture(unit)));
  return out;
}

struct Case {
  gfx::FeatureLevel api;
  quality::TierRequest tier;
};

class StateCachePasses : public testing::TestWithParam<Case> {};

TEST_P(StateCachePasses, GlStateAfterEachPassIsWhatThePassSet) {
  const Case c = GetParam();
  std::string why;
  if (!haveContext(gfx::contextApi(c.api), &why)) GTEST_SKIP() << "no context: " << why;
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  render::ViewRequest req = viewRequest();
  req.api = c.api;
  req.tier = c.tier;
  req.width = req.height = 64;
  auto view = render::setupView(*level, req);
  ASSERT_TRUE(view.ok()) << view.message();
  std::vector<std::string> passes, problems;
  view->renderer->setPassObserver([&](std::string_view pass, const gfx::StateCache& cache) {
    passes.emplace_back(pass);
    for (const std::string& m : mismatches(cache)) problems.push_back(std::string(pass) + ": " + m);
  });
  const render::CameraView camera = mainCamera(1.0f);
  for (int frame = 0; frame < 2; ++frame) {
    passes.clear();
    auto image = renderRgb(*view, camera);
    ASSERT_TRUE(image.ok()) << image.message();
    std::string list;
    for (const std::string& p : passes) list += p + "; ";
    std::set<std::string> seen(passes.begin(), passes.end());
    EXPECT_TRUE(seen.count("opaque surfaces")) << list;
    EXPECT_TRUE(seen.count("end of frame")) << list;
    EXPECT_EQ(seen.count("shadow casters"), view->tier.tier == quality::ShadowTier::StaticOnly ? 0u : 1u) << list;
    EXPECT_EQ(seen.count("esm blur"), view->tier.tier == quality::ShadowTier::StaticEsm ? 1u : 0u) << list;
  }
  for (const std::string& p : problems) ADD_FAILURE() << p;
  // The frame leaves what kEndOfFrameState says.
  EXPECT_TRUE(gfx::readPipelineState() == render::kEndOfFrameState) << describe(gfx::readPipelineState());
  EXPECT_EQ(gfx::readCurrentProgram(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    ApiTier, StateCachePasses,
    testing::Values(Case{gfx::FeatureLevel::Gles2, quality::TierRequest::Esm},
                    Case{gfx::FeatureLevel::Gles2, quality::TierRequest::Hard},
                    Case{gfx::FeatureLevel::Gles2, quality::TierRequest::Static},
                    Case{gfx::FeatureLevel::Gl3, quality::TierRequest::Esm},
                    Case{gfx::FeatureLevel::Gl3, quality::TierRequest::Hard},
                    Case{gfx::FeatureLevel::Gl3, quality::TierRequest::Static}),
    [](const testing::TestParamInfo<Case>& p) {
      return std::string(gfx::featureLevelName(p.param.api)) + "_" + quality::requestName(p.param.tier);
    });

// The cache on its own, on a context: redundant state costs nothing, and state
// changed behind the cache's back is repaired after invalidate().
TEST(StateCache, SkipsRepeatsAndRepairsAfterInvalidate) {
  std::string why;
  if (!haveContext(platform::Api::GLES2, &why)) GTEST_SKIP() << "no GLES2 context: " << why;
  auto ctx = platform::createHeadlessContext(platform::Api::GLES2, platform::ContextOptions{});
  ASSERT_TRUE(ctx.ok()) << ctx.message();
  gfx::StateCache cache;
  cache.apply(render::kOpaqueState);
  EXPECT_TRUE(gfx::readPipelineState() == render::kOpaqueState);
  const int first = cache.glCalls();
  EXPECT_GT(first, 0);
  cache.apply(render::kOpaqueState);
  EXPECT_EQ(cache.glCalls(), first) << "a repeated state issued GL calls";
  cache.apply(render::kBlendState);  // blend on, depth writes off: two changes
  EXPECT_TRUE(gfx::readPipelineState() == render::kBlendState);
  EXPECT_EQ(cache.glCalls(), first + 2);
  // Behind the cache's back: it still believes blending is on.
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  cache.invalidate();
  cache.apply(render::kBlendState);
  EXPECT_TRUE(gfx::readPipelineState() == render::kBlendState) << describe(gfx::readPipelineState());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace glim::test
