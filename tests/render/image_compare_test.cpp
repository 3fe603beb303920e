// The layered golden comparison on synthetic images: each layer accepts what it
// is for and nothing more, so a real regression cannot hide in a looser layer.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/render/image_compare.h"
#include "tests/render/tier_level.h"

namespace glim::test {
namespace {

// A 64x64 image: a dark square [20, 40)^2 on a mid-grey gradient.
RgbImage pattern(int shiftX = 0) {
  RgbImage img;
  img.width = img.height = 64;
  img.rgb.resize(64 * 64 * 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      uint8_t* p = img.at(x, y);
      const bool inside = x >= 20 + shiftX && x < 40 + shiftX && y >= 20 && y < 40;
      const uint8_t v = inside ? uint8_t(30) : uint8_t(120 + x);
      p[0] = v;
      p[1] = uint8_t(v / 2 + 10);
      p[2] = uint8_t(200 - v / 2);
    }
  return img;
}

TEST(ImageCompare, IdenticalAndSmallNoiseAreStrict) {
  RgbImage a = pattern(), b = pattern();
  EXPECT_EQ(compareImages(a, b).level, MatchLevel::Strict);
  for (size_t i = 0; i < b.rgb.size(); i += 7) b.rgb[i] = uint8_t(std::min(255, b.rgb[i] + 2));
  CompareResult r = compareImages(a, b);
  EXPECT_EQ(r.level, MatchLevel::Strict) << r.summary();
  EXPECT_EQ(r.maxDiff, 2);
}

TEST(ImageCompare, AnEdgeMovedByOnePixelIsAShift) {
  CompareResult r = compareImages(pattern(1), pattern(0));
  EXPECT_GT(r.strictFailures, 0u);
  EXPECT_EQ(r.level, MatchLevel::Shifted) << r.summary();
  // Two pixels is not a 1-pixel shift, and it changes too many blurred pixels.
  r = compareImages(pattern(2), pattern(0));
  EXPECT_GT(r.shiftFailures, 0u);
  EXPECT_EQ(r.level, MatchLevel::Different) << r.summary();
}

TEST(ImageCompare, IsolatedOutliersPassBlurredOnlyWhenFew) {
  RgbImage a = pattern();
  // 8 single pixels off by 60: no 3x3 neighbour matches, blurred they differ by 60/9 < 8.
  for (int k = 0; k < 8; ++k) a.at(4 + 7 * k, 50)[1] = uint8_t(a.at(4 + 7 * k, 50)[1] + 60);
  CompareResult r = compareImages(a, pattern());
  EXPECT_EQ(r.shiftFailures, 8u);
  EXPECT_EQ(r.level, MatchLevel::Blurred) << r.summary();
  // A uniform change of 10/255 over the whole image is a real difference.
  RgbImage b = pattern();
  for (uint8_t& v : b.rgb) v = uint8_t(std::min(255, v + 10));
  r = compareImages(b, pattern());
  EXPECT_EQ(r.level, MatchLevel::Different) << r.summary();
  EXPECT_NEAR(r.meanAbsDiff, 10.0, 0.5);
}

TEST(ImageCompare, SizeMismatchIsDifferent) {
  RgbImage a = pattern(), b;
  b.width = b.height = 32;
  b.rgb.assign(32 * 32 * 3, 0);
  CompareResult r = compareImages(a, b);
  EXPECT_EQ(r.level, MatchLevel::Different);
  EXPECT_NE(r.summary().find("size differs"), std::string::npos);
}

TEST(ImageCompare, PngRoundTripAndDiffImage) {
  const std::string dir = testOutputDir("compare");
  const std::string path = dir + "/pattern.png";
  ASSERT_TRUE(writePng(path, pattern()).ok());
  auto back = readPng(path);
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->rgb, pattern().rgb);
  RgbImage d = diffImage(pattern(1), pattern(0), 8);
  EXPECT_EQ(d.at(30, 30)[0], 0);
  EXPECT_EQ(d.at(20, 30)[0], 255);  // 140 - 30, amplified and clamped
  auto missing = readPng(dir + "/no-such-file.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("no-such-file.png"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace glim::test
