// Error bounds of the quantisers the format relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "runtime/math/half_float.h"
#include "runtime/math/octahedral.h"
#include "runtime/math/unorm.h"

namespace glim {
namespace {

TEST(Quantise, Unorm16PositionErrorWithinHalfStep) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float origins[] = {-1000.0f, -3.0f, 0.0f, 250.0f};
  const float extents[] = {0.01f, 1.0f, 30.0f, 65.0f};
  for (float origin : origins) {
    for (float extent : extents) {
      // Half a step, plus float rounding of the decode at this magnitude.
      const float bound = math::rangeError16(extent) + 4.0f * std::nextafter(std::fabs(origin) + extent, 1e9f) * 1.2e-7f;
      for (int i = 0; i < 20000; ++i) {
        const float x = origin + u(rng) * extent;
        const float back = math::decodeInRange16(math::encodeInRange16(x, origin, extent), origin, extent);
        ASSERT_LE(std::fabs(back - x), bound) << "origin " << origin << " extent " << extent << " x " << x;
      }
      EXPECT_EQ(math::encodeInRange16(origin, origin, extent), 0);
    }
  }
  EXPECT_EQ(math::encodeInRange16(3.0f, 1.0f, 2.0f), 65535);  // the far end of the box
  EXPECT_EQ(math::encodeInRange16(5.0f, 5.0f, 0.0f), 0);      // flat axis
  EXPECT_EQ(math::encodeUnorm16(std::nanf("")), 0);
}

TEST(Quantise, Snorm16Symmetric) {
  EXPECT_EQ(math::encodeSnorm16(1.0f), 32767);
  EXPECT_EQ(math::encodeSnorm16(-1.0f), -32767);
  EXPECT_EQ(math::encodeSnorm16(0.0f), 0);
  EXPECT_EQ(math::decodeSnorm16(-32768), -1.0f);
  for (int q = -32767; q <= 32767; q += 7) EXPECT_EQ(math::encodeSnorm16(math::decodeSnorm16(static_cast<int16_t>(q))), q);
}

TEST(Quantise, OctahedralNormalAngularErrorBound) {
  std::mt19937 rng(11);
  std::normal_distribution<float> g;
  float worst = 0.0f;
  std::vector<glm::vec3> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
                                 {1, 1, 1}, {-1, -1, -1}, {1, -1, 0}, {0, 1, -1e-7f}};
  for (int i = 0; i < 200000; ++i) dirs.emplace_back(g(rng), g(rng), g(rng));
  for (glm::vec3 d : dirs) {
    if (glm::length(d) < 1e-6f) continue;
    d = glm::normalize(d);
    const glm::vec3 back = math::decodeOctSnorm16(math::encodeOctSnorm16(d));
    EXPECT_NEAR(glm::length(back), 1.0f, 1e-6f);
    // atan2(|a x b|, a.b) in double: acos of a float dot cannot resolve 1e-4 rad.
    const glm::dvec3 a(back), b(d);
    const auto angle = static_cast<float>(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
    worst = std::max(worst, angle);
  }
  EXPECT_LE(worst, math::kOctSnorm16MaxErrorRadians) << "worst angular error " << worst << " rad";
  std::printf("octahedral snorm16: worst angular error %.3g rad over %zu directions\n", worst, dirs.size());
}

TEST(Quantise, HalfFloatExhaustiveRoundTripAndRelativeError) {
  // Every half that is not NaN converts to float and back unchanged.
  for (uint32_t h = 0; h < 65536; ++h) {
    const float f = math::halfToFloat(static_cast<uint16_t>(h));
    if (std::isnan(f)) {
      EXPECT_TRUE(std::isnan(math::halfToFloat(math::floatToHalf(f))));
      continue;
    }
    ASSERT_EQ(math::floatToHalf(f), h) << "half 0x" << std::hex << h;
  }
  EXPECT_EQ(math::halfToFloat(0x3C00), 1.0f);
  EXPECT_EQ(math::halfToFloat(0x7BFF), 65504.0f);
  EXPECT_EQ(math::halfToFloat(0x0001), std::ldexp(1.0f, -24));
  EXPECT_TRUE(std::isinf(math::halfToFloat(math::floatToHalf(65520.0f))));  // rounds past the largest half
  EXPECT_EQ(math::halfToFloat(math::floatToHalf(65519.0f)), 65504.0f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> e(-14.0f, 15.9f);
  for (int i = 0; i < 100000; ++i) {
    const float x = std::exp2(e(rng)) * ((i & 1) ? -1.0f : 1.0f);
    const float back = math::halfToFloat(math::floatToHalf(x));
    ASSERT_LE(std::fabs(back - x), std::fabs(x) * math::kHalfRelativeError) << x;
  }
  // Round to nearest even at a tie: 1 + 2^-11 lies halfway between 1 and 1 + 2^-10.
  EXPECT_EQ(math::floatToHalf(1.0f + std::ldexp(1.0f, -11)), 0x3C00);
  EXPECT_EQ(math::floatToHalf(1.0f + 3.0f * std::ldexp(1.0f, -11)), 0x3C02);
}

}  // namespace
}  // namespace glim
