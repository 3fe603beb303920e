// createHeadlessContext: both APIs, every provider, failure reporting,
// repeated creation, and switching between providers in one process.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "platform/context.h"
#include "platform/gl.h"
#include "platform/gl_context_info.h"
#include "tests/platform/provider_cases.h"

namespace glim::platform {
namespace {

TEST(Context, DefaultOrderMakesGles2Context) {
  auto context = createHeadlessContext(Api::GLES2);
  ASSERT_TRUE(context) << context.message();
  EXPECT_EQ(context.value()->api(), Api::GLES2);
  EXPECT_TRUE(context.value()->isCurrent());
  const GlVersion version = currentGlVersion();
  EXPECT_GE(version.major, 2);
  // On EGL the context is ES; OSMesa's stand-in is desktop with ES2 compatibility.
  EXPECT_EQ(version.es, context.value()->provider() != Provider::OSMesa);
}

TEST(Context, DefaultOrderMakesGl3CoreContext) {
  auto context = createHeadlessContext(Api::GL3);
  ASSERT_TRUE(context) << context.message();
  const GlVersion version = currentGlVersion();
  EXPECT_FALSE(version.es);
  EXPECT_GE(version.major * 10 + version.minor, 33);
  EXPECT_TRUE(currentContextIsCoreProfile());
}

TEST(Context, EmptyOrderIsAnError) {
  ContextOptions options;
  options.order.clear();
  auto context = createHeadlessContext(Api::GL3, options);
  ASSERT_FALSE(context);
  EXPECT_NE(context.message().find("lists no provider"), std::string::npos) << context.message();
}

TEST(Context, InvalidSizeIsAnError) {
  ContextOptions options;
  options.width = 0;
  auto context = createHeadlessContext(Api::GLES2, options);
  ASSERT_FALSE(context);
  EXPECT_NE(context.message().find("invalid size 0x64"), std::string::npos) << context.message();
}

TEST(Context, FailureNamesEveryProviderTriedAndWhy) {
  // OSMesa's buffer is client memory of WxH: a size past its limit fails
  // before anything is allocated, once per listed provider.
  ContextOptions options;
  options.width = options.height = 1 << 20;
  options.order = {Provider::OSMesa, Provider::OSMesa};
  auto context = createHeadlessContext(Api::GL3, options);
  ASSERT_FALSE(context);
  const std::string& message = context.message();
  EXPECT_NE(message.find("no headless GL context for GL3"), std::string::npos) << message;
  const std::string why = "osmesa: 1048576x1048576 exceeds OSMesa's largest buffer";
  const size_t first = message.find(why);
  ASSERT_NE(first, std::string::npos) << message;
  EXPECT_NE(message.find(why, first + 1), std::string::npos) << message;
}

TEST(Context, ProviderNamesRoundTrip) {
  for (Provider p : {Provider::EglSurfaceless, Provider::EglDevice, Provider::EglDefaultDisplay,
                     Provider::OSMesa}) {
    Provider parsed = Provider::OSMesa;
    ASSERT_TRUE(parseProvider(providerName(p), &parsed)) << providerName(p);
    EXPECT_EQ(parsed, p);
  }
  Provider unused;
  EXPECT_FALSE(parseProvider("glx", &unused));
  Api api;
  EXPECT_TRUE(parseApi("gl3", &api));
  EXPECT_EQ(api, Api::GL3);
  EXPECT_FALSE(parseApi("gles3", &api));
}

TEST(Context, VersionStringsParse) {
  GlVersion es = parseGlVersion("OpenGL ES 3.2 Mesa 22.3.6");
  EXPECT_TRUE(es.es);
  EXPECT_EQ(es.major, 3);
  EXPECT_EQ(es.minor, 2);
  GlVersion desktop = parseGlVersion("4.5 (Core Profile) Mesa 22.3.6");
  EXPECT_FALSE(desktop.es);
  EXPECT_EQ(desktop.major, 4);
  EXPECT_EQ(desktop.minor, 5);
  GlVersion es1 = parseGlVersion("OpenGL ES-CM 1.1 Mesa");
  EXPECT_TRUE(es1.es);
  EXPECT_EQ(es1.major, 1);
  EXPECT_EQ(parseGlVersion(nullptr).major, 0);
  EXPECT_EQ(parseGlVersion("garbage").major, 0);
}

TEST(Context, DebugOptionTurnsOnDebugOutput) {
  for (Provider provider : {Provider::EglSurfaceless, Provider::OSMesa}) {
    ContextOptions options;
    options.debug = true;
    options.order = {provider};
    auto context = createHeadlessContext(Api::GL3, options);
    if (!context && provider != Provider::OSMesa) continue;  // no surfaceless EGL here
    ASSERT_TRUE(context) << context.message();
    EXPECT_EQ(glIsEnabled(GL_DEBUG_OUTPUT), GL_TRUE) << providerName(provider);
    EXPECT_EQ(glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS), GL_TRUE) << providerName(provider);
  }
}

// Contexts of both providers alive at once: each draws into its own state.
TEST(Context, SwitchesBetweenEglAndOsMesa) {
  ContextOptions eglOnly;
  eglOnly.order = {Provider::EglSurfaceless, Provider::EglDevice};
  auto egl = createHeadlessContext(Api::GL3, eglOnly);
  if (!egl) GTEST_SKIP() << "no EGL context here: " << egl.message();
  ContextOptions osmesaOnly;
  osmesaOnly.order = {Provider::OSMesa};
  auto osmesa = createHeadlessContext(Api::GL3, osmesaOnly);
  ASSERT_TRUE(osmesa) << osmesa.message();
  EXPECT_TRUE(osmesa.value()->isCurrent());
  EXPECT_FALSE(egl.value()->isCurrent());

  // Set a clear colour in each, then check each kept its own.
  glClearColor(0.25f, 0.0f, 0.0f, 1.0f);
  ASSERT_TRUE(egl.value()->makeCurrent());
  glClearColor(0.75f, 0.0f, 0.0f, 1.0f);
  for (int round = 0; round < 3; ++round) {
    GLfloat color[4] = {};
    ASSERT_TRUE(osmesa.value()->makeCurrent());
    glGetFloatv(GL_COLOR_CLEAR_VALUE, color);
    EXPECT_FLOAT_EQ(color[0], 0.25f);
    ASSERT_TRUE(egl.value()->makeCurrent());
    glGetFloatv(GL_COLOR_CLEAR_VALUE, color);
    EXPECT_FLOAT_EQ(color[0], 0.75f);
  }
  egl.value()->releaseCurrent();
  EXPECT_FALSE(egl.value()->isCurrent());
  EXPECT_EQ(currentHeadlessContext(), nullptr);
}

// Each thread has its own current context and its own function table.
TEST(Context, ThreadsEachHaveTheirOwnCurrentContext) {
  std::atomic<int> failures{0};
  auto work = [&](float value) {
    auto context = createHeadlessContext(Api::GL3);
    if (!context) {
      ++failures;
      return;
    }
    for (int i = 0; i < 50; ++i) {
      glClearColor(value, 0.0f, 0.0f, 1.0f);
      GLfloat color[4] = {};
      glGetFloatv(GL_COLOR_CLEAR_VALUE, color);
      if (color[0] != value || currentHeadlessContext() != context.value().get()) ++failures;
    }
  };
  std::thread a(work, 0.25f), b(work, 0.5f);
  a.join();
  b.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(currentHeadlessContext(), nullptr);  // none was made on this thread
}

class ContextPerProvider : public testing::TestWithParam<test::ProviderCase> {};

TEST_P(ContextPerProvider, CreatesWorkingContext) {
  GLIM_CONTEXT_OR_SKIP(context, GetParam());
  EXPECT_EQ(context->provider(), GetParam().provider);
  EXPECT_EQ(context->api(), GetParam().api);
  EXPECT_FALSE(context->platformInfo().empty());
  EXPECT_EQ(currentHeadlessContext(), context.get());
  EXPECT_NE(glGetString(GL_RENDERER), nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(ContextPerProvider, CreateAndDestroyRepeatedly) {
  ContextOptions options;
  options.order = {GetParam().provider};
  for (int i = 0; i < 12; ++i) {
    auto context = createHeadlessContext(GetParam().api, options);
    if (!context) {
      if (GetParam().provider == Provider::OSMesa) FAIL() << context.message();
      GTEST_SKIP() << "provider not available here: " << context.message();
    }
    // Real work each time, so a half-torn-down previous context would show.
    glClearColor(float(i) / 16.0f, 0.0f, 0.0f, 1.0f);
    GLfloat color[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, color);
    ASSERT_FLOAT_EQ(color[0], float(i) / 16.0f) << "iteration " << i;
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "iteration " << i;
  }
  EXPECT_EQ(currentHeadlessContext(), nullptr);
}

INSTANTIATE_TEST_SUITE_P(AllProviders, ContextPerProvider,
                         testing::ValuesIn(test::allProviderCases()), test::caseName);

}  // namespace
}  // namespace glim::platform
