// Real rendering on every provider: a clear plus a shader-drawn triangle into
// an FBO, read back with glReadPixels (ESSL 1.00 on GLES2, GLSL 330 on GL3).
#include <gtest/gtest.h>

#include <cstdlib>

#include "platform/device_caps.h"
#include "platform/gl.h"
#include "tests/platform/gl_test_support.h"
#include "tests/platform/provider_cases.h"

namespace glim::platform {
namespace {

class RenderPerProvider : public testing::TestWithParam<test::ProviderCase> {};

int channel(const std::vector<std::uint8_t>& pixels, int width, int x, int y, int c) {
  return pixels[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4u +
                static_cast<size_t>(c)];
}

TEST_P(RenderPerProvider, ClearAndTriangleReadBack) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const Api api = GetParam().api;
  constexpr int kSize = 32;
  test::ColorTarget target = test::makeRgba8Target(kSize, kSize);
  ASSERT_NE(target.framebuffer, 0u) << "RGBA8 FBO incomplete";

  std::string log;
  GLuint program = test::linkProgram(test::positionVertexShader(api),
                                     test::colorFragmentShader(api), &log);
  ASSERT_NE(program, 0u) << log;

  // The program's uniform is visible through glGetActiveUniform.
  GLint uniformCount = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &uniformCount);
  ASSERT_EQ(uniformCount, 1);
  char name[32] = {};
  GLint size = 0;
  GLenum type = 0;
  glGetActiveUniform(program, 0, sizeof name, nullptr, &size, &type, name);
  EXPECT_STREQ(name, "color");
  EXPECT_EQ(type, GLenum(GL_FLOAT_VEC4));

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(program);
  glUniform4f(glGetUniformLocation(program, "color"), 1.0f, 0.5f, 0.25f, 1.0f);
  // Lower-left half of the target: the triangle (-1,-1) (1,-1) (-1,1).
  const float triangle[9] = {-1.0f, -1.0f, 0.0f, 1.0f, -1.0f, 0.0f, -1.0f, 1.0f, 0.0f};
  test::drawTriangle(api, program, triangle);
  const std::vector<std::uint8_t> pixels = test::readRgba8(kSize, kSize);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  // Inside the triangle: (255, 128, 64) within one step of rounding.
  for (auto [x, y] : {std::pair{2, 2}, std::pair{10, 4}, std::pair{4, 20}}) {
    EXPECT_EQ(channel(pixels, kSize, x, y, 0), 255) << x << "," << y;
    EXPECT_NEAR(channel(pixels, kSize, x, y, 1), 128, 1) << x << "," << y;
    EXPECT_NEAR(channel(pixels, kSize, x, y, 2), 64, 1) << x << "," << y;
    EXPECT_EQ(channel(pixels, kSize, x, y, 3), 255) << x << "," << y;
  }
  // Outside: the clear colour.
  for (auto [x, y] : {std::pair{30, 30}, std::pair{20, 25}}) {
    EXPECT_EQ(channel(pixels, kSize, x, y, 0), 0) << x << "," << y;
    EXPECT_EQ(channel(pixels, kSize, x, y, 2), 255) << x << "," << y;
  }
  // Exactly the pixels whose centre lies below the diagonal x + y = size.
  int covered = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) covered += channel(pixels, kSize, x, y, 0) == 255;
  EXPECT_NEAR(covered, kSize * kSize / 2, kSize);

  glDeleteProgram(program);
  test::destroyTarget(target);
}

// GPU timing through the table: core names on GL3, EXT names on ES.
TEST_P(RenderPerProvider, TimerQueryMeasuresDrawing) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  const DeviceCaps caps = queryDeviceCaps();
  if (!caps.ext.EXT_disjoint_timer_query) GTEST_SKIP() << "no timer queries on this context";
  const bool core = caps.api == Api::GL3;
  auto genQueries = core ? glGenQueries : glGenQueriesEXT;
  auto beginQuery = core ? glBeginQuery : glBeginQueryEXT;
  auto endQuery = core ? glEndQuery : glEndQueryEXT;
  auto getResult = core ? glGetQueryObjectui64v : glGetQueryObjectui64vEXT;
  auto deleteQueries = core ? glDeleteQueries : glDeleteQueriesEXT;

  test::ColorTarget target = test::makeRgba8Target(256, 256);
  ASSERT_NE(target.framebuffer, 0u);
  GLuint query = 0;
  genQueries(1, &query);
  beginQuery(GL_TIME_ELAPSED_EXT, query);
  for (int i = 0; i < 8; ++i) {
    glClearColor(float(i) / 8.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  endQuery(GL_TIME_ELAPSED_EXT);
  GLuint64 nanoseconds = 0;
  getResult(query, GL_QUERY_RESULT_EXT, &nanoseconds);  // waits for the result
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_GT(nanoseconds, 0u);
  EXPECT_LT(nanoseconds, 60ull * 1000 * 1000 * 1000);
  deleteQueries(1, &query);
  test::destroyTarget(target);
}

INSTANTIATE_TEST_SUITE_P(AllProviders, RenderPerProvider,
                         testing::ValuesIn(test::allProviderCases()), test::caseName);

}  // namespace
}  // namespace glim::platform
