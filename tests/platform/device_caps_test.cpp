// DeviceCaps: sane values on every provider, the documented meaning of the
// extension booleans per API, and the JSON / text forms.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "platform/device_caps.h"
#include "platform/gl.h"
#include "tests/platform/provider_cases.h"

namespace glim::platform {
namespace {

class CapsPerProvider : public testing::TestWithParam<test::ProviderCase> {};

TEST_P(CapsPerProvider, AreSane) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  EXPECT_EQ(caps.api, GetParam().api);
  const int version = caps.majorVersion * 10 + caps.minorVersion;
  if (caps.api == Api::GL3) {
    EXPECT_FALSE(caps.es);
    EXPECT_GE(version, 33);
  } else {
    EXPECT_GE(version, 20);
    EXPECT_EQ(caps.es, GetParam().provider != Provider::OSMesa);
  }
  EXPECT_FALSE(caps.glslVersion.empty());
  EXPECT_FALSE(caps.vendor.empty());
  EXPECT_FALSE(caps.renderer.empty());
  EXPECT_EQ(caps.version, reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  EXPECT_GE(caps.maxTextureSize, 2048);
  EXPECT_GE(caps.maxCubeMapTextureSize, 1024);
  EXPECT_GE(caps.maxRenderbufferSize, 1);
  EXPECT_GE(caps.maxFragmentTextureUnits, 8);
  EXPECT_GE(caps.maxCombinedTextureUnits, caps.maxFragmentTextureUnits);
  EXPECT_GE(caps.maxVertexAttribs, 8);
  EXPECT_GE(caps.maxVaryingVectors, 8);
  EXPECT_GE(caps.maxFragmentUniformVectors, 16);
  EXPECT_GE(caps.maxVertexUniformVectors, 128);
  EXPECT_GE(caps.maxViewportWidth, caps.maxTextureSize > 4096 ? 4096 : caps.maxTextureSize);
  EXPECT_GE(caps.maxAnisotropy, 1.0f);
  if (caps.fragmentHighpFloat) {
    EXPECT_GE(caps.fragmentHighpFloatBits, 16);
  }
  EXPECT_GT(caps.extensions.size(), 0u);
  // The ES 2.0 baseline glim's GLES2 tier needs everywhere.
  EXPECT_TRUE(caps.ext.OES_depth_texture);
  EXPECT_TRUE(caps.ext.OES_element_index_uint);
  EXPECT_TRUE(caps.ext.OES_standard_derivatives);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(CapsPerProvider, ExtensionBooleansFollowTheirDefinition) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  if (caps.es) {
    // On ES, a boolean is the extension string.
    EXPECT_EQ(caps.ext.OES_texture_half_float, caps.hasExtension("GL_OES_texture_half_float"));
    EXPECT_EQ(caps.ext.EXT_shadow_samplers, caps.hasExtension("GL_EXT_shadow_samplers"));
    EXPECT_EQ(caps.ext.OES_depth_texture, caps.hasExtension("GL_OES_depth_texture"));
  } else if (caps.api == Api::GL3) {
    // Core in 3.3.
    EXPECT_TRUE(caps.ext.OES_texture_half_float);
    EXPECT_TRUE(caps.ext.OES_texture_float);
    EXPECT_TRUE(caps.ext.EXT_color_buffer_float);
    EXPECT_TRUE(caps.ext.EXT_shadow_samplers);
    EXPECT_GT(caps.maxSamples, 0);
    EXPECT_TRUE(caps.renderableDepthTexture);
    EXPECT_TRUE(caps.renderableHalfFloat);
  } else {
    // GLES2 on a desktop context: no OES half-float/float textures.
    EXPECT_FALSE(caps.ext.OES_texture_half_float);
    EXPECT_FALSE(caps.ext.OES_texture_float);
    EXPECT_FALSE(caps.renderableHalfFloat);
    EXPECT_FALSE(caps.renderableFloat);
    EXPECT_TRUE(caps.hasExtension("GL_ARB_ES2_compatibility"));
  }
  if (caps.renderableHalfFloat) {
    EXPECT_TRUE(caps.ext.OES_texture_half_float);
  }
  if (caps.renderableFloat) {
    EXPECT_TRUE(caps.ext.OES_texture_float);
  }
}

TEST_P(CapsPerProvider, JsonHasEveryField) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  const nlohmann::json j = nlohmann::json::parse(toJson(caps));
  EXPECT_EQ(j.at("api"), apiName(caps.api));
  EXPECT_EQ(j.at("maxTextureSize").get<int>(), caps.maxTextureSize);
  EXPECT_EQ(j.at("maxFragmentTextureUnits").get<int>(), caps.maxFragmentTextureUnits);
  EXPECT_EQ(j.at("renderableHalfFloat").get<bool>(), caps.renderableHalfFloat);
  EXPECT_EQ(j.at("ext").at("OES_depth_texture").get<bool>(), caps.ext.OES_depth_texture);
  EXPECT_EQ(j.at("ext").size(), 18u);
  EXPECT_EQ(j.at("extensions").size(), caps.extensions.size());
  const std::string text = toText(caps);
  EXPECT_NE(text.find("maxTextureSize"), std::string::npos);
  EXPECT_NE(text.find(caps.renderer), std::string::npos);
}

TEST_P(CapsPerProvider, QueryLeavesBindingsAsItFoundThem) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  GLuint texture = 0, framebuffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  (void)queryDeviceCaps();
  GLint boundTexture = 0, boundFramebuffer = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &boundTexture);
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &boundFramebuffer);
  EXPECT_EQ(GLuint(boundTexture), texture);
  EXPECT_EQ(GLuint(boundFramebuffer), framebuffer);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
}

INSTANTIATE_TEST_SUITE_P(AllProviders, CapsPerProvider,
                         testing::ValuesIn(test::allProviderCases()), test::caseName);

TEST(DeviceCaps, EmptyWithoutCurrentContext) {
  const DeviceCaps caps = queryDeviceCaps();
  EXPECT_EQ(caps.majorVersion, 0);
  EXPECT_TRUE(caps.extensions.empty());
}

TEST(DeviceCaps, IsPlainCopyableData) {
  static_assert(std::is_copy_constructible_v<DeviceCaps>);
  static_assert(std::is_copy_assignable_v<DeviceCaps>);
  DeviceCaps a;
  a.maxTextureSize = 4096;
  a.extensions = {"GL_OES_depth_texture"};
  DeviceCaps b = a;
  b.maxTextureSize = 2048;  // a device profile clamping a copy
  EXPECT_EQ(a.maxTextureSize, 4096);
  EXPECT_TRUE(b.hasExtension("GL_OES_depth_texture"));
  EXPECT_FALSE(b.hasExtension("GL_OES_depth"));
}

}  // namespace
}  // namespace glim::platform
