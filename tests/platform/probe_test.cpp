// The renderability booleans of DeviceCaps agree with an actual attempt:
// render a value above 1 into the candidate target and read it back through
// a second pass, or draw depth into a depth texture and sample it.
#include <gtest/gtest.h>

#include <cmath>

#include "platform/device_caps.h"
#include "platform/feature_probe.h"
#include "platform/gl.h"
#include "tests/platform/gl_test_support.h"
#include "tests/platform/provider_cases.h"

namespace glim::platform {
namespace {

constexpr int kSize = 8;

struct SourceTexture {
  GLuint texture = 0;
  GLuint framebuffer = 0;
  bool complete = false;
};

SourceTexture makeSource(const TextureFormat& format, GLenum attachment) {
  while (glGetError() != GL_NO_ERROR) {
  }
  SourceTexture source;
  glGenTextures(1, &source.texture);
  glBindTexture(GL_TEXTURE_2D, source.texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(format.internalFormat), kSize, kSize, 0, format.format,
               format.type, nullptr);
  if (glGetError() != GL_NO_ERROR) return source;
  glGenFramebuffers(1, &source.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, source.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, source.texture, 0);
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (attachment == GL_DEPTH_ATTACHMENT && version[0] != 'O') {
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
  }
  source.complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glViewport(0, 0, kSize, kSize);
  return source;
}

void destroySource(SourceTexture& source) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (source.framebuffer != 0) glDeleteFramebuffers(1, &source.framebuffer);
  glDeleteTextures(1, &source.texture);
  while (glGetError() != GL_NO_ERROR) {
  }
}

// Samples `texture` times `scale` into an RGBA8 target; returns the red byte.
int sampleRed(Api api, GLuint texture, float scale) {
  test::ColorTarget target = test::makeRgba8Target(kSize, kSize);
  std::string log;
  GLuint program =
      test::linkProgram(test::positionVertexShader(api), test::sampleFragmentShader(api), &log);
  EXPECT_NE(program, 0u) << log;
  glUseProgram(program);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(glGetUniformLocation(program, "image"), 0);
  glUniform1f(glGetUniformLocation(program, "scale"), scale);
  glUniform2f(glGetUniformLocation(program, "size"), float(kSize), float(kSize));
  glDisable(GL_DEPTH_TEST);
  test::drawFullscreen(api, program);
  const int red = test::readRgba8(kSize, kSize)[(kSize / 2 * kSize + kSize / 2) * 4];
  glDeleteProgram(program);
  test::destroyTarget(target);
  return red;
}

// True when a colour value of 2.0 survives a round trip through the target.
bool colorTargetHoldsValuesAboveOne(Api api, const TextureFormat& format) {
  SourceTexture source = makeSource(format, GL_COLOR_ATTACHMENT0);
  bool holds = false;
  if (source.complete) {
    std::string log;
    GLuint program =
        test::linkProgram(test::positionVertexShader(api), test::colorFragmentShader(api), &log);
    EXPECT_NE(program, 0u) << log;
    glUseProgram(program);
    glUniform4f(glGetUniformLocation(program, "color"), 2.0f, 2.0f, 2.0f, 1.0f);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    test::drawFullscreen(api, program);
    glDeleteProgram(program);
    // 2.0 * 0.25 = 0.5 -> 128; a target clamping at 1 gives 64.
    const int red = sampleRed(api, source.texture, 0.25f);
    holds = std::abs(red - 128) <= 2;
  }
  destroySource(source);
  return holds;
}

// True when depth drawn at NDC z = 0.5 (window depth 0.75) reads back.
bool depthTextureHoldsDrawnDepth(Api api, const TextureFormat& format) {
  SourceTexture source = makeSource(format, GL_DEPTH_ATTACHMENT);
  bool holds = false;
  if (source.complete) {
    std::string log;
    GLuint program =
        test::linkProgram(test::positionVertexShader(api), test::colorFragmentShader(api), &log);
    EXPECT_NE(program, 0u) << log;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    test::drawFullscreen(api, program, 0.5f);
    glDeleteProgram(program);
    const int red = sampleRed(api, source.texture, 1.0f);
    holds = std::abs(red - 191) <= 2;
  }
  destroySource(source);
  return holds;
}

class ProbePerProvider : public testing::TestWithParam<test::ProviderCase> {};

TEST_P(ProbePerProvider, HalfFloatProbeAgreesWithRendering) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  EXPECT_EQ(caps.renderableHalfFloat,
            colorTargetHoldsValuesAboveOne(caps.api, halfFloatColorFormat(caps.api)));
}

TEST_P(ProbePerProvider, FloatProbeAgreesWithRendering) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  EXPECT_EQ(caps.renderableFloat,
            colorTargetHoldsValuesAboveOne(caps.api, floatColorFormat(caps.api)));
}

TEST_P(ProbePerProvider, DepthTextureProbeAgreesWithRendering) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  EXPECT_EQ(caps.renderableDepthTexture,
            depthTextureHoldsDrawnDepth(caps.api, depthTextureFormat(caps.api)));
}

INSTANTIATE_TEST_SUITE_P(AllProviders, ProbePerProvider,
                         testing::ValuesIn(test::allProviderCases()), test::caseName);

}  // namespace
}  // namespace glim::platform
