// Properties of the pre-integrated skin terms and their LUT export.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <regex>

#include <sys/wait.h>

#include <unistd.h>

#include <gtest/gtest.h>
#include <OpenImageIO/imageio.h>

#include "cooker/skin/skin_lut.h"

namespace glim::cook::skin {
namespace {

const SkinProfile kProfile = dEonLuebkeProfile();
constexpr SkinConvention kConventions[] = {SkinConvention::Glim, SkinConvention::Penner};

double clampedCosine(double ndotl) { return std::max(0.0, ndotl); }

double maxAbs(const glm::dvec3& v) { return std::max(std::abs(v.x), std::max(std::abs(v.y), std::abs(v.z))); }

TEST(SkinQuadrature, MissesAnUngradedNarrowPeak) {
  // Why the pre-integration grades its breakpoints: on [0, 2] the 15 nodes
  // never come near a peak 1e-3 wide at 0, and the error estimate sees nothing.
  auto peak = [](double x) { return glm::dvec3(std::exp(-x * x / (2e-6))); };
  EXPECT_LT(integrateAdaptive(peak, 0.0, 2.0).value.x, 1e-12);
  EXPECT_NEAR(integrateAdaptive(peak, 0.0, 2.0, gradedBreakpoints(0.0, 2.0, 24)).value.x,
              0.5 * std::sqrt(2.0 * std::numbers::pi * 1e-6), 1e-13);
}

TEST(SkinQuadrature, IntegratesPeaksAndKinksToTolerance) {
  // A Gaussian 1e-3 wide at a breakpoint, and |x - 0.3| with its kink given.
  auto peak = [](double x) { return glm::dvec3(std::exp(-x * x / (2e-6)), 1.0, x * x); };
  const QuadratureResult r = integrateAdaptive(peak, -1.0, 2.0, gradedBreakpoints(0.0, 2.0, 24));
  EXPECT_NEAR(r.value.x, std::sqrt(2.0 * std::numbers::pi * 1e-6), 1e-12);
  EXPECT_NEAR(r.value.y, 3.0, 1e-13);
  EXPECT_NEAR(r.value.z, 3.0, 1e-12);  // (8 + 1) / 3
  auto kink = [](double x) { return glm::dvec3(std::abs(x - 0.3)); };
  EXPECT_NEAR(integrateAdaptive(kink, 0.0, 1.0, {0.3}).value.x, 0.045 + 0.245, 1e-14);
}

TEST(SkinLut, DirectConvergesToClampedCosineAsRadiusGrows) {
  for (SkinConvention conv : kConventions) {
    double previous = std::numeric_limits<double>::infinity();
    for (double r : {2.0, 4.0, 8.0, 16.0, 64.0, 256.0, 1024.0}) {
      double worst = 0.0;
      for (int i = 0; i <= 40; ++i) {
        const double nl = -1.0 + i / 20.0;
        worst = std::max(worst, maxAbs(integrateDirectRing(kProfile, conv, nl, r) -
                                       glm::dvec3(clampedCosine(nl))));
      }
      EXPECT_LT(worst, previous) << conventionName(conv) << " r = " << r;
      previous = worst;
    }
    EXPECT_LT(previous, 2e-3) << conventionName(conv) << ": D at r = 1024 mm";
  }
}

TEST(SkinLut, DirectIsMonotoneInNdotLAndBounded) {
  SkinLutOptions options;
  options.ndotlSamples = 65;
  options.curvatureSamples = 9;
  for (SkinConvention conv : kConventions) {
    const SkinLut lut = buildSkinLut(kProfile, conv, options);
    for (size_t j = 0; j < lut.grid.radiiMm.size(); ++j) {
      for (size_t i = 0; i < lut.grid.ndotl.size(); ++i) {
        const glm::dvec3& d = lut.directAt(j, i);
        for (int k = 0; k < 3; ++k) {
          EXPECT_GE(d[k], 0.0);
          EXPECT_LE(d[k], 1.0 + 1e-12);
          if (i > 0) {
            EXPECT_GE(d[k], lut.directAt(j, i - 1)[k] - 1e-12) << "r " << lut.grid.radiiMm[j];
          }
        }
      }
    }
  }
}

TEST(SkinLut, RingIntegralOfDirectTermIsConserved) {
  // In glim's convention (ring over +-pi) the ring convolution keeps the
  // circle integral of the clamped cosine: Int_{-pi}^{pi} D = 2, i.e.
  // Int_0^pi D d theta = 1. A check of the normalisation and the quadrature.
  for (double r : {2.0, 5.0}) {
    auto d = [&](double theta) { return integrateDirectRing(kProfile, SkinConvention::Glim, std::cos(theta), r); };
    QuadratureOptions outer;
    outer.absTolerance = 1e-9;
    const glm::dvec3 total = integrateAdaptive(d, 0.0, std::numbers::pi, {0.5 * std::numbers::pi}, outer).value;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(total[k], 1.0, 1e-7) << "r = " << r << " channel " << k;
  }
}

TEST(SkinLut, ClosedFormZonalProjectionMatchesNestedQuadrature) {
  // integrateIndirect integrates theta in closed form; integrate D(theta) numerically instead.
  for (SkinConvention conv : kConventions) {
    const double r = 3.0;
    auto moment = [&](int l) {
      auto f = [&, l](double theta) {
        const double p = l == 0 ? 0.282094791773878 : 0.488602511902920 * std::cos(theta);
        return integrateDirectRing(kProfile, conv, std::cos(theta), r) * (p * std::sin(theta));
      };
      QuadratureOptions outer;
      outer.absTolerance = 1e-9;
      return 2.0 * std::numbers::pi * integrateAdaptive(f, 0.0, std::numbers::pi, {0.5 * std::numbers::pi}, outer).value;
    };
    const ZonalCoefficients z = integrateIndirectRing(kProfile, conv, r);
    EXPECT_LT(maxAbs(z.zh0 - moment(0)), 1e-7) << conventionName(conv);
    EXPECT_LT(maxAbs(z.zh1 - moment(1)), 1e-7) << conventionName(conv);
  }
}

TEST(SkinLut, ZonalCoefficientsTendToLambert) {
  for (SkinConvention conv : kConventions) {
    const ZonalCoefficients far = integrateIndirectRing(kProfile, conv, 200.0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(far.zh0[k], kLambertZH0, 1e-3) << conventionName(conv);
      EXPECT_NEAR(far.zh1[k], kLambertZH1, 1e-3) << conventionName(conv);
    }
  }
  // glim's LUT already reaches Lambert at its largest radius.
  const ZonalCoefficients r16 = integrateIndirect(kProfile, SkinConvention::Glim, 16.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(r16.zh0[k], kLambertZH0, 1e-3);
    EXPECT_NEAR(r16.zh1[k], kLambertZH1, 1e-3);
  }
}

TEST(SkinLut, ZonalCoefficientsStayBounded) {
  // Scattering moves light towards the terminator, where the sphere measure is
  // largest: ZH0 rises a little above Lambert at small r (as the seed's fitted
  // curve does) while ZH1, the cosine moment, falls; both are monotone in r.
  for (SkinConvention conv : kConventions) {
    glm::dvec3 lastZh0(1e9), lastZh1(-1e9);
    for (double r = 2.0; r <= 16.0; r += 1.0) {
      const ZonalCoefficients z = integrateIndirect(kProfile, conv, r);
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(z.zh0[k], kLambertZH0 - 1e-9);
        EXPECT_LE(z.zh0[k], conv == SkinConvention::Glim ? kLambertZH0 + 0.02 : kLambertZH0 + 0.1);
        EXPECT_LE(z.zh1[k], kLambertZH1 + 1e-9);
        EXPECT_GT(z.zh1[k], 0.85);
        EXPECT_LE(z.zh0[k], lastZh0[k] + 1e-12);
        EXPECT_GE(z.zh1[k], lastZh1[k] - 1e-12);
      }
      lastZh0 = z.zh0;
      lastZh1 = z.zh1;
    }
  }
}

TEST(SkinLut, HardCasesAreFiniteAndClamped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (SkinConvention conv : kConventions) {
    for (double r : {-5.0, 0.0, 0.5, 2.0, 16.0, 1e9, nan, inf, -inf}) {
      for (double nl : {-1.0, 1.0, -2.0, 2.0, 0.0, nan}) {
        const glm::dvec3 d = integrateDirect(kProfile, conv, nl, r);
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(d[k])) << "r " << r << " nl " << nl;
      }
      const ZonalCoefficients z = integrateIndirect(kProfile, conv, r);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(z.zh0[k]) && std::isfinite(z.zh1[k]));
    }
    // Out-of-range radii take the nearest end of [2, 16].
    EXPECT_EQ(integrateDirect(kProfile, conv, 0.3, 100.0), integrateDirect(kProfile, conv, 0.3, 16.0));
    EXPECT_EQ(integrateDirect(kProfile, conv, 0.3, 0.1), integrateDirect(kProfile, conv, 0.3, 2.0));
    EXPECT_EQ(integrateIndirect(kProfile, conv, 1.0).zh1, integrateIndirect(kProfile, conv, 2.0).zh1);
    // N.L = -1 is fully dark for Penner's half ring; glim's full ring lets a trace through at r = 2.
    const glm::dvec3 back = integrateDirect(kProfile, conv, -1.0, 2.0);
    if (conv == SkinConvention::Penner) {
      EXPECT_EQ(maxAbs(back), 0.0);
    } else {
      EXPECT_LT(maxAbs(back), 0.01);
    }
  }
  EXPECT_DOUBLE_EQ(radiusFromCurvature(0.0), 16.0);
  EXPECT_DOUBLE_EQ(radiusFromCurvature(1.0), 2.0);
  EXPECT_DOUBLE_EQ(radiusFromCurvature(-1.0), 16.0);
  EXPECT_DOUBLE_EQ(radiusFromCurvature(7.0), 2.0);
  EXPECT_DOUBLE_EQ(radiusFromCurvature(nan), 16.0);
  EXPECT_NEAR(curvatureFromRadius(4.0), (0.25 - 0.0625) / 0.4375, 1e-15);
}

TEST(SkinLut, QuadratureToleranceChangesValuesBelowOneInABillion) {
  QuadratureOptions tight;
  tight.absTolerance = 1e-14;
  for (SkinConvention conv : kConventions) {
    for (double r : {2.0, 16.0}) {
      for (double nl : {-0.35, 0.5}) {
        EXPECT_LT(maxAbs(integrateDirect(kProfile, conv, nl, r) - integrateDirect(kProfile, conv, nl, r, tight)), 1e-9);
      }
      EXPECT_LT(maxAbs(integrateIndirect(kProfile, conv, r).zh1 - integrateIndirect(kProfile, conv, r, tight).zh1), 1e-9);
    }
  }
}

class SkinLutExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("glim_skin_lut_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    SkinLutOptions options;
    options.ndotlSamples = 17;
    options.curvatureSamples = 5;
    lut_ = buildSkinLut(kProfile, SkinConvention::Glim, options);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
  SkinLut lut_;
};

std::vector<float> readImage(const std::string& path, int& w, int& h) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  w = in->spec().width;
  h = in->spec().height;
  std::vector<float> px(size_t(w) * h * in->spec().nchannels);
  if (!in->read_image(0, 0, 0, -1, OIIO::TypeDesc::FLOAT, px.data())) return {};
  return px;
}

TEST_F(SkinLutExport, ImagesRoundTrip) {
  ASSERT_TRUE(writeDirectLutImage(lut_, path("d.exr")).ok());
  ASSERT_TRUE(writeDirectLutImage(lut_, path("d.png")).ok());
  ASSERT_TRUE(writeIndirectLutImage(lut_, path("i.exr")).ok());
  ASSERT_TRUE(writeIndirectLutImage(lut_, path("i.png")).ok());
  int w = 0, h = 0;
  const std::vector<float> exr = readImage(path("d.exr"), w, h);
  ASSERT_EQ(w, 17);
  ASSERT_EQ(h, 5);
  const std::vector<float> png = readImage(path("d.png"), w, h);
  ASSERT_EQ(png.size(), exr.size());
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 17; ++i) {
      for (int k = 0; k < 3; ++k) {
        const double v = lut_.directAt(j, i)[k];
        EXPECT_FLOAT_EQ(exr[(j * 17 + i) * 3 + k], float(v));
        EXPECT_NEAR(png[(j * 17 + i) * 3 + k], v, 0.6 / 65535.0);
      }
    }
  }
  const std::vector<float> zpng = readImage(path("i.png"), w, h);
  ASSERT_EQ(w, 5);
  ASSERT_EQ(h, 2);
  EXPECT_NEAR(zpng[3 * 4 + 0] * 0.3 + 0.75, lut_.zonal[4].zh0.x, 1e-4);
  EXPECT_NEAR(zpng[(5 + 0) * 3 + 1] * 0.3 + 0.75, lut_.zonal[0].zh1.y, 1e-4);
  EXPECT_FALSE(std::filesystem::exists(path("d.exr.tmp.exr")));
}

TEST_F(SkinLutExport, TablesAndErrors) {
  ASSERT_TRUE(writeDirectLutCsv(lut_, path("d.csv")).ok());
  ASSERT_TRUE(writeIndirectLutCsv(lut_, path("i.csv")).ok());
  ASSERT_TRUE(writeLutCppTable(lut_, path("t.h"), "skin_test").ok());
  std::ifstream csv(path("d.csv"));
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 1 + 17 * 5);
  std::ifstream table(path("t.h"));
  const std::string text((std::istreambuf_iterator<char>(table)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("constexpr float kDirect[85][3]"), std::string::npos);
  // Every literal is a valid C++ float ("1.0f", never "1f").
  EXPECT_FALSE(std::regex_search(text, std::regex(R"([\s{,]-?\d+f)")));

  const Status badExt = writeDirectLutImage(lut_, path("d.bmp2"));
  ASSERT_FALSE(badExt.ok());
  EXPECT_NE(badExt.message().find("d.bmp2"), std::string::npos);
  const Status badDir = writeDirectLutCsv(lut_, path("missing/d.csv"));
  ASSERT_FALSE(badDir.ok());
  EXPECT_NE(badDir.message().find("missing/d.csv"), std::string::npos);
}

TEST(SkinLutCli, WritesEveryFileAndFailsWithExitCode2) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("glim_skin_cli_" + std::to_string(::getpid()));
  const std::string tool = GLIM_BIN_DIR "/glim-skin-lut";
  const std::string quiet = " > " + (dir / "log.txt").string() + " 2>&1";
  std::filesystem::create_directories(dir);
  const std::string run = tool + " -o " + dir.string() + " --convention penner --ndotl 9 --curvature 5";
  ASSERT_EQ(std::system((run + quiet).c_str()), 0);
  for (const char* f : {"skin_direct_penner.exr", "skin_direct_penner.png", "skin_indirect_penner.exr",
                        "skin_indirect_penner.png", "skin_direct_penner.csv", "skin_indirect_penner.csv",
                        "skin_lut_penner.h", "skin_hand_fit.glsl", "skin_fit_penner.glsl",
                        "skin_fit_report.md"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  }
  auto exitCode = [&](const std::string& args) {
    const int status = std::system((tool + args + quiet).c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(exitCode(""), 2);
  EXPECT_EQ(exitCode(" -o " + dir.string() + " --ndotl 1"), 2);
  EXPECT_EQ(exitCode(" -o " + dir.string() + " --ndotl 9x"), 2);
  EXPECT_EQ(exitCode(" -o " + dir.string() + " --convention mine"), 2);
  EXPECT_EQ(exitCode(" -o /proc/glim-no-such-dir"), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glim::cook::skin
