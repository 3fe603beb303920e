// The hand fit against its quoted numbers (docs/skin.md), the automatic fit against
// the hand fit, and the GLSL the runtime will embed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include <unistd.h>

#include "cooker/skin/fit.h"
#include "cooker/skin/glsl_approximation.h"
#include "cooker/skin/glsl_op_count.h"

namespace glim::cook::skin {
namespace {

const SkinProfile kProfile = dEonLuebkeProfile();

// Reference samples and fits are computed once per test process, and only
// those a test asks for (ctest runs every test in its own process).
const ReferenceSamples& designReference(SkinConvention conv) {
  static const ReferenceSamples glim = sampleReference(kProfile, SkinConvention::Glim, designErrorGrid());
  static const ReferenceSamples penner = sampleReference(kProfile, SkinConvention::Penner, designErrorGrid());
  return conv == SkinConvention::Glim ? glim : penner;
}

struct ConventionFit {
  ReferenceSamples fitGrid;
  SkinFit fit;
  explicit ConventionFit(SkinConvention conv) {
    FitOptions o;
    o.convention = conv;
    fitGrid = sampleReference(kProfile, conv, skin::fitGrid(o));
    fit = fitSkinApproximation(fitGrid, handFit(), o);
  }
};

const ConventionFit& fitted(SkinConvention conv) {
  if (conv == SkinConvention::Glim) {
    static const ConventionFit glim(SkinConvention::Glim);
    return glim;
  }
  static const ConventionFit penner(SkinConvention::Penner);
  return penner;
}

TEST(SkinHandFit, ParameterisedFormEqualsTheSeedVerbatim) {
  const SkinFit hand = handFit();
  for (int j = 0; j <= 40; ++j) {
    const float c = j / 40.0f;
    for (int i = 0; i <= 80; ++i) {
      const float nl = -1.0f + i / 40.0f;
      const glm::vec3 a = evalDirectApprox(hand, nl, c), b = evalDirectSeedVerbatim(nl, c);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 2e-6f) << "c " << c << " nl " << nl;
    }
    const ZonalApprox a = evalIndirectApprox(hand, c), b = evalIndirectSeedVerbatim(c);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(a.zh0[k], b.zh0[k], 1e-6f);
      EXPECT_NEAR(a.zh1[k], b.zh1[k], 1e-6f);
    }
  }
}

TEST(SkinHandFit, ReproducesDesignNumbersInPennersConvention) {
  // The maxima are quoted to three digits (docs/skin.md): within half a unit of the
  // last digit plus rounding of our own float evaluation (0.0006).
  const ApproximationError e = measureApproximationError(handFit(), designReference(SkinConvention::Penner));
  EXPECT_NEAR(e.direct.max.x, 0.114, 6e-4);
  EXPECT_NEAR(e.direct.max.y, 0.022, 6e-4);
  EXPECT_NEAR(e.direct.max.z, 0.006, 6e-4);
  EXPECT_NEAR(e.zh0.max.x, 0.048, 6e-4);
  EXPECT_NEAR(e.zh1.max.x, 0.129, 6e-4);
  // Both indirect maxima are at r = 2, the "lost red".
  const ZonalApprox atR2 = evalIndirectApprox(handFit(), 1.0f);
  EXPECT_NEAR(std::abs(atR2.zh0.x - designReference(SkinConvention::Penner).zonal[0].zh0.x), e.zh0.max.x, 1e-9);
  EXPECT_NEAR(std::abs(atR2.zh1.x - designReference(SkinConvention::Penner).zonal[0].zh1.x), e.zh1.max.x, 1e-9);
  // The G mean agrees (0.0048 quoted); the R and B means do not (0.0147 and
  // 0.0008 quoted) on any grid we tried: docs/skin.md. Pin what we measure.
  EXPECT_NEAR(e.direct.mean.y, 0.0048, 2e-4);
  EXPECT_NEAR(e.direct.mean.x, 0.00996, 1e-4);
  EXPECT_NEAR(e.direct.mean.z, 0.00059, 2e-5);
}

void expectNoRegression(const ApproximationError& hand, const ApproximationError& fit, const char* where) {
  const ChannelError ChannelErrorsHand[] = {hand.direct, hand.zh0, hand.zh1};
  const ChannelError ChannelErrorsFit[] = {fit.direct, fit.zh0, fit.zh1};
  const char* names[] = {"direct", "zh0", "zh1"};
  for (int t = 0; t < 3; ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(ChannelErrorsFit[t].max[k], ChannelErrorsHand[t].max[k]) << where << " " << names[t] << " max ch " << k;
      EXPECT_LE(ChannelErrorsFit[t].mean[k], ChannelErrorsHand[t].mean[k]) << where << " " << names[t] << " mean ch " << k;
    }
  }
}

void expectFitNeverRegresses(SkinConvention conv) {
  const SkinFit hand = handFit();
  const SkinFit& fit = fitted(conv).fit;
  const std::string name = conventionName(conv);
  const ReferenceSamples& design = designReference(conv);
  expectNoRegression(measureApproximationError(hand, design), measureApproximationError(fit, design), (name + " design grid").c_str());
  const ReferenceSamples& grid = fitted(conv).fitGrid;
  expectNoRegression(measureApproximationError(hand, grid), measureApproximationError(fit, grid), (name + " fit grid").c_str());
  // An independent grid, uniform in curvature like the LUT, sharing no radius with the fit grid's.
  const ReferenceSamples dense = sampleReference(kProfile, conv, uniformCurvatureGrid(37, 81));
  expectNoRegression(measureApproximationError(hand, dense), measureApproximationError(fit, dense), (name + " dense grid").c_str());
}

TEST(SkinAutoFit, NeverRegressesAboveTheHandFitInPennersConvention) {
  expectFitNeverRegresses(SkinConvention::Penner);
  // The hand fit's worst errors are red at r = 2 (the "lost red"); the fit cuts them well below.
  const ApproximationError e = measureApproximationError(fitted(SkinConvention::Penner).fit, designReference(SkinConvention::Penner));
  EXPECT_LT(e.zh0.max.x, 0.01);
  EXPECT_LT(e.zh1.max.x, 0.01);
  EXPECT_LT(e.direct.max.x, 0.05);
  // Deterministic: the same samples and options give the same bits.
  FitOptions o;
  o.convention = SkinConvention::Penner;
  const SkinFit again = fitSkinApproximation(fitted(SkinConvention::Penner).fitGrid, handFit(), o);
  EXPECT_EQ(std::memcmp(&again, &fitted(SkinConvention::Penner).fit, sizeof(SkinFit)), 0);
}

TEST(SkinAutoFit, NeverRegressesAboveTheHandFitInGlimsConvention) {
  expectFitNeverRegresses(SkinConvention::Glim);
}

TEST(SkinAutoFit, ApproximationsAreFiniteOnHardInputs) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const SkinFit& fit : {handFit(), fitted(SkinConvention::Glim).fit}) {
    for (float c : {-1.0f, 0.0f, 1.0f, 2.0f, nan}) {
      for (float nl : {-2.0f, -1.0f, 0.0f, 1.0f, 2.0f, nan}) {
        const glm::vec3 d = evalDirectApprox(fit, nl, c);
        for (int k = 0; k < 3; ++k) {
          EXPECT_TRUE(std::isfinite(d[k]));
          EXPECT_GE(d[k], -0.05f);
          EXPECT_LE(d[k], 1.05f);
        }
      }
      const ZonalApprox z = evalIndirectApprox(fit, c);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(z.zh0[k]) && std::isfinite(z.zh1[k]));
    }
    EXPECT_EQ(evalDirectApprox(fit, 0.4f, 3.0f), evalDirectApprox(fit, 0.4f, 1.0f));
    EXPECT_EQ(evalDirectApprox(fit, 5.0f, 0.5f), evalDirectApprox(fit, 1.0f, 0.5f));
  }
}

GlslOpCount count(const std::string& src) {
  auto c = countGlslOps(src, "test.glsl");
  EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.message());
  return c.ok() ? *c : GlslOpCount{};
}

TEST(SkinGlslOpCount, CountsKnownSnippets) {
  GlslOpCount c = count("float f(float a) { return a * 2.0 + 1.0; }");
  EXPECT_EQ(c.instructions, 1);
  EXPECT_EQ(c.mads, 1);
  c = count("vec3 f(vec3 a, float b) {\n  vec3 c = clamp(a * b, 0.0, 1.0);\n  return mix(a, c, 0.5);\n}");
  EXPECT_EQ(c.instructions, 3);
  EXPECT_EQ(c.scalarOps, 9);
  EXPECT_EQ(c.builtinCalls, 2);
  c = count("float f(float a) { return a * (1.0 / 14.0) - 2.0 * 3.0; }");  // constants fold
  EXPECT_EQ(c.instructions, 1);
  c = count("vec3 f(vec3 a) { vec3 b = a; b.z *= a.x; return vec3(b.x, 1.0, a.y) / a; }");
  EXPECT_EQ(c.instructions, 2);
  EXPECT_EQ(c.scalarOps, 4);
  EXPECT_EQ(c.divisions, 1);
  c = count("void f(float a, out vec2 b) { b = vec2(a) * a + vec2(1.0, 2.0); b *= b; }");
  EXPECT_EQ(c.instructions, 2);
  EXPECT_EQ(c.scalarOps, 4);
}

TEST(SkinGlslOpCount, RejectsWhatItCannotCount) {
  auto bad = countGlslOps("float f(float a) {\n  return texture2D(s, a);\n}", "skin.glsl");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("skin.glsl: line 2"), std::string::npos) << bad.message();
  EXPECT_FALSE(countGlslOps("float f(float a) { return b; }", "x").ok());
  EXPECT_FALSE(countGlslOps("float f(float a) { return a", "x").ok());
}

TEST(SkinGlslOpCount, SurvivesEveryTruncationOfTheGeneratedText) {
  // Every prefix either counts or fails with a message; none hangs or crashes.
  const std::string src = generateSkinGlsl(handFit(), "test");
  size_t failures = 0;
  for (size_t n = 0; n < src.size(); ++n) {
    auto c = countGlslOps(src.substr(0, n), "prefix.glsl");
    if (!c.ok()) {
      ++failures;
      EXPECT_EQ(c.message().rfind("prefix.glsl: line ", 0), 0u) << c.message();
    }
  }
  EXPECT_GT(failures, src.size() / 2);
  EXPECT_TRUE(countGlslOps(src, "full.glsl").ok());
}

TEST(SkinGlsl, FittedFormCostsNoMoreThanTheHandFit) {
  const SkinFit hand = handFit();
  for (const SkinFit* fit : {&fitted(SkinConvention::Glim).fit}) {
    const GlslOpCount hd = count(generateDirectGlsl(hand.direct));
    const GlslOpCount fd = count(generateDirectGlsl(fit->direct));
    const GlslOpCount hi = count(generateIndirectGlsl(hand.indirect));
    const GlslOpCount fi = count(generateIndirectGlsl(fit->indirect));
    EXPECT_GT(hd.instructions, 15);
    EXPECT_LE(fd.instructions, hd.instructions);
    EXPECT_LE(fd.scalarOps, hd.scalarOps);
    EXPECT_GT(hi.instructions, 10);
    EXPECT_LE(fi.instructions, hi.instructions);
    EXPECT_LE(fi.scalarOps, hi.scalarOps);
  }
}

TEST(SkinGlsl, FloatLiteralsRoundTrip) {
  for (float v : {0.0f, 1.0f, -0.9f, 0.0714285746f, 846.917297f, 1e-7f, -649.859192f}) {
    const std::string s = glslFloat(v);
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), v) << s;
  }
}

TEST(SkinGlsl, CompilesAsGlslEs100AndGlsl330) {
#ifndef GLIM_GLSLANG_VALIDATOR
  GTEST_SKIP() << "glslangValidator not found at configure time (glslang-tools)";
#else
  const std::string body = generateSkinGlsl(fitted(SkinConvention::Glim).fit, "test");
  const auto dir = std::filesystem::temp_directory_path() / ("glim_skin_glsl_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  struct Dialect { const char* header; const char* out; const char* file; };
  const Dialect dialects[] = {
      {"#version 100\nprecision mediump float;\n", "gl_FragColor", "es100.frag"},
      {"#version 330 core\nout vec4 fragColor;\n", "fragColor", "gl330.frag"}};
  for (const Dialect& d : dialects) {
    const auto path = dir / d.file;
    std::ofstream(path) << d.header << body
                        << "void main() {\n  vec3 zh0; vec3 zh1;\n  skinIndirect(0.5, zh0, zh1);\n  "
                        << d.out << " = vec4(skinDirect(0.2, 0.5) + zh0 + zh1, 1.0);\n}\n";
    const std::string cmd = std::string(GLIM_GLSLANG_VALIDATOR) + " " + path.string() + " > " +
                            (dir / "log.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << d.file << ":\n"
                                           << std::ifstream(dir / "log.txt").rdbuf();
  }
  std::filesystem::remove_all(dir);
#endif
}

}  // namespace
}  // namespace glim::cook::skin
