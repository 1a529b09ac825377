// tests/unit/drivers/edge_guard_test.cpp — the interrupt-storm guard: admits edges up to the
// physical rate per window, trips above it, counts storms and retries after the hold-off.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/encoder/edge_guard.hpp"

#include <gtest/gtest.h>

namespace {

TEST(EdgeRateGuardTest, AdmitsTheLimitInEveryWindowAndTripsOneEdgeAbove) {
  drivers::EdgeRateGuard guard(44, 122);
  for (uint16_t window = 1; window < 600; ++window) {  // wraps the 8-bit window twice
    for (int edge = 0; edge < 44; ++edge) {
      ASSERT_TRUE(guard.admit(static_cast<uint8_t>(window))) << window << " " << edge;
    }
  }
  EXPECT_FALSE(guard.isTripped());
  EXPECT_EQ(guard.trips(), 0U);
  EXPECT_FALSE(guard.admit(static_cast<uint8_t>(599)));  // the 45th edge of one window
  EXPECT_TRUE(guard.isTripped());
  EXPECT_EQ(guard.trips(), 1U);
}

TEST(EdgeRateGuardTest, RetriesOnlyAfterTheHoldOffAcrossTheWindowWrap) {
  drivers::EdgeRateGuard guard(2, 122);
  const uint8_t trippedAt = 200;
  EXPECT_TRUE(guard.admit(trippedAt));
  EXPECT_TRUE(guard.admit(trippedAt));
  EXPECT_FALSE(guard.admit(trippedAt));
  EXPECT_FALSE(guard.retry(trippedAt));
  EXPECT_FALSE(guard.retry(static_cast<uint8_t>(trippedAt + 121)));  // wraps through 0
  EXPECT_TRUE(guard.isTripped());
  EXPECT_TRUE(guard.retry(static_cast<uint8_t>(trippedAt + 122)));
  EXPECT_FALSE(guard.isTripped());
  EXPECT_FALSE(guard.retry(static_cast<uint8_t>(trippedAt + 123))) << "retried once";
  // Re-armed with an empty window: the storm is back, it trips again and counts.
  const uint8_t again = static_cast<uint8_t>(trippedAt + 122);
  EXPECT_TRUE(guard.admit(again));
  EXPECT_TRUE(guard.admit(again));
  EXPECT_FALSE(guard.admit(again));
  EXPECT_EQ(guard.trips(), 2U);
}

TEST(EdgeRateGuardTest, TripCountSaturates) {
  drivers::EdgeRateGuard guard(0, 1);
  for (int i = 0; i < 300; ++i) {
    EXPECT_FALSE(guard.admit(static_cast<uint8_t>(i)));
    EXPECT_TRUE(guard.retry(static_cast<uint8_t>(i + 1)));
  }
  EXPECT_EQ(guard.trips(), 255U);
}

}  // namespace
