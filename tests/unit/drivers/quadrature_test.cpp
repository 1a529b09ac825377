// tests/unit/drivers/quadrature_test.cpp — 4x quadrature decoding, invalid transitions, speed.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/encoder/quadrature.hpp"

#include <gtest/gtest.h>

#include "drivers/host/fake_io.hpp"

namespace {

// One electrical cycle with A leading B: (A,B) = 00 -> 10 -> 11 -> 01 -> 00.
constexpr bool kForward[4][2] = {{true, false}, {true, true}, {false, true}, {false, false}};

TEST(QuadratureDecoderTest, CountsFourEdgesPerCycleInEachDirection) {
  drivers::QuadratureDecoder decoder;
  decoder.reset(false, false);
  for (int cycle = 0; cycle < 10; ++cycle) {
    for (const auto& s : kForward) {
      decoder.onEdge(s[0], s[1]);
    }
  }
  EXPECT_EQ(decoder.count(), 40);
  for (int cycle = 0; cycle < 25; ++cycle) {
    for (int i = 2; i >= -1; --i) {  // 01, 11, 10, 00: the reverse sequence
      const auto& s = i >= 0 ? kForward[i] : kForward[3];
      decoder.onEdge(s[0], s[1]);
    }
  }
  EXPECT_EQ(decoder.count(), 40 - 100);
  EXPECT_EQ(decoder.invalidTransitions(), 0);
}

TEST(QuadratureDecoderTest, BothChannelsChangingIsInvalidAndNotCounted) {
  drivers::QuadratureDecoder decoder;
  decoder.reset(false, false);
  decoder.onEdge(true, true);    // 00 -> 11: a lost edge
  decoder.onEdge(false, false);  // 11 -> 00: another
  decoder.onEdge(true, false);   // 00 -> 10: valid again
  EXPECT_EQ(decoder.count(), 1);
  EXPECT_EQ(decoder.invalidTransitions(), 2);
}

TEST(QuadratureDecoderTest, RepeatedLevelsWithoutChangeDoNotCount) {
  drivers::QuadratureDecoder decoder;
  decoder.reset(true, false);
  decoder.onEdge(true, false);
  decoder.onEdge(true, false);
  EXPECT_EQ(decoder.count(), 0);
  EXPECT_EQ(decoder.invalidTransitions(), 0);
}

TEST(EncoderSpeedsTest, ComputesEachWheelsSpeedFromCountsOverTheCommonInterval) {
  // 64 CPR x 4 edges x 30:1 gearbox = 7680 counts per wheel revolution.
  drivers::EncoderSpeeds<3> speeds(7680.0f, 1.0e6f);  // a microsecond clock
  float radPerS[3] = {-1.0f, -1.0f, -1.0f};
  const int32_t start[3] = {0, 100, -50};
  speeds.update(start, 1000000, radPerS);
  for (float w : radPerS) {
    EXPECT_FLOAT_EQ(w, 0.0f) << "first sample has no interval";
  }
  // In 100 ms: a quarter turn forward, standing, a tenth of a turn backward.
  const int32_t later[3] = {1920, 100, -50 - 768};
  speeds.update(later, 1100000, radPerS);
  EXPECT_NEAR(radPerS[0], 15.70796f, 1e-3f);
  EXPECT_FLOAT_EQ(radPerS[1], 0.0f);
  EXPECT_NEAR(radPerS[2], -6.283185f, 1e-3f);
  EXPECT_NEAR(speeds.angleRad(0), 1920.0f / 7680.0f * 6.2831853f, 1e-5f);
  EXPECT_NEAR(speeds.angleRad(2), -818.0f / 7680.0f * 6.2831853f, 1e-5f);
  speeds.update(later, 1100000, radPerS);
  EXPECT_FLOAT_EQ(radPerS[0], 0.0f) << "no interval: no speed, not a division by zero";
}

TEST(EncoderSpeedsTest, SurvivesTheCycleCounterWrapping) {
  // The kernel's 32-bit cycle counter at 16 MHz wraps every 268 s; 5 ms is 80000 cycles.
  drivers::EncoderSpeeds<1> speed(100.0f, 16.0e6f);
  float radPerS[1] = {0.0f};
  const int32_t first[1] = {0};
  const int32_t second[1] = {10};
  speed.update(first, 0xFFFFFF00U, radPerS);
  speed.update(second, 0xFFFFFF00U + 80000U, radPerS);
  EXPECT_NEAR(radPerS[0], 10.0f / 100.0f * 6.2831853f / 0.005f, 0.05f);
}

TEST(QuadratureEncoderTest, ShellReadsThePinsInTheIsr) {
  using A = host::FakePin<1>;
  using B = host::FakePin<2>;
  using Encoder = drivers::QuadratureEncoder<A, B>;
  Encoder::initialize();
  EXPECT_FALSE(A::isOutput() || B::isOutput());
  ASSERT_TRUE(A::level() && B::level()) << "pull-ups on: an idle encoder reads 11";
  // A leading B from 11: 01, 00, 10, 11.
  const bool cycle[4][2] = {{false, true}, {false, false}, {true, false}, {true, true}};
  for (const auto& s : cycle) {
    A::level() = s[0];
    B::level() = s[1];
    Encoder::onEdgeIsr();
  }
  EXPECT_EQ(Encoder::count(), 4);
  EXPECT_EQ(Encoder::invalidTransitions(), 0);
}

}  // namespace
