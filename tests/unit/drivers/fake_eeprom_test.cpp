// tests/unit/drivers/fake_eeprom_test.cpp — the host EEPROM (avr::Eeprom's interface): erased at
// power-on, one programmed byte per poll, equal bytes skipped, one EEPROM per I/O bank.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "drivers/host/fake_io.hpp"

namespace {

using host::FakeEeprom;

TEST(FakeEepromTest, ErasedAtPowerOnAndOneProgrammedBytePerPoll) {
  host::IoBank bank;
  host::setIoBank(&bank);
  uint8_t read[4] = {};
  ASSERT_TRUE(FakeEeprom::read(100, read, 4));
  EXPECT_EQ(read[0], 0xFF);
  EXPECT_EQ(read[3], 0xFF);

  const uint8_t data[4] = {1, 0xFF, 3, 4};  // the second byte already holds its value
  ASSERT_TRUE(FakeEeprom::update(100, data, 4));
  EXPECT_FALSE(FakeEeprom::update(200, data, 1)) << "one update at a time";
  int polls = 0;
  while (!FakeEeprom::isIdle()) {
    FakeEeprom::poll();
    ++polls;
  }
  EXPECT_EQ(polls, 3) << "three bytes to program, one per poll; the equal one skipped";
  EXPECT_EQ(FakeEeprom::bytesWritten(), 3U);
  ASSERT_TRUE(FakeEeprom::read(100, read, 4));
  EXPECT_EQ(read[0], 1);
  EXPECT_EQ(read[2], 3);
  EXPECT_EQ(read[3], 4);
  EXPECT_FALSE(FakeEeprom::read(4095, read, 2)) << "past the end";
  EXPECT_FALSE(FakeEeprom::update(4094, data, 4));

  host::IoBank other;  // another MCU's EEPROM
  host::setIoBank(&other);
  ASSERT_TRUE(FakeEeprom::read(100, read, 1));
  EXPECT_EQ(read[0], 0xFF);
  host::setIoBank(nullptr);
}

}  // namespace
