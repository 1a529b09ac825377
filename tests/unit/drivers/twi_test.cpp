// tests/unit/drivers/twi_test.cpp — the ATmega2560 TWI master state machine fed with TWSR codes,
// the shared timing bound, and the host TWI bus (routing, wire time, timeout, faults).
// SPDX-License-Identifier: Apache-2.0
#include "drivers/bus/twi.hpp"

#include <gtest/gtest.h>

#include <ostream>
#include <vector>

#include "drivers/avr/twi_engine.hpp"
#include "drivers/host/twi_bus.hpp"
#include "kernel/port.hpp"
#include "kernel/port/host/virtual_clock.hpp"

namespace {

using avr::TwiEngine;
using avr::TwiStep;
using drivers::TwiStatus;
namespace twsr = avr::twsr;
namespace clock = kernel::port::host;

constexpr uint8_t kStart = 0xA5;    // TWINT TWSTA TWEN TWIE
constexpr uint8_t kNext = 0x85;     // TWINT TWEN TWIE
constexpr uint8_t kNextAck = 0xC5;  // TWINT TWEA TWEN TWIE
constexpr uint8_t kStop = 0x94;     // TWINT TWSTO TWEN
constexpr uint8_t kRelease = 0x84;  // TWINT TWEN

TEST(TwiEngineTest, ControlValuesAreTheDatasheetBitCombinations) {
  EXPECT_EQ(TwiEngine::kControlStart, kStart);
  EXPECT_EQ(TwiEngine::kControlNext, kNext);
  EXPECT_EQ(TwiEngine::kControlNextAck, kNextAck);
  EXPECT_EQ(TwiEngine::kControlStop, kStop);
  EXPECT_EQ(TwiEngine::kControlRelease, kRelease);
}

TEST(TwiEngineTest, WriteThenRepeatedStartReadOfFourteenBytes) {
  TwiEngine engine;
  const uint8_t tx[1] = {0x3B};
  uint8_t rx[14] = {};
  ASSERT_EQ(engine.begin(0x68, tx, 1, rx, 14), kStart);
  EXPECT_EQ(engine.status(), TwiStatus::Busy);

  TwiStep step = engine.onStatus(twsr::START, 0);
  EXPECT_TRUE(step.writesData);
  EXPECT_EQ(step.data, 0xD0);  // SLA+W
  EXPECT_EQ(step.control, kNext);
  step = engine.onStatus(twsr::MT_SLA_ACK, 0);
  EXPECT_TRUE(step.writesData);
  EXPECT_EQ(step.data, 0x3B);
  EXPECT_EQ(step.control, kNext);
  step = engine.onStatus(twsr::MT_DATA_ACK, 0);
  EXPECT_FALSE(step.writesData);
  EXPECT_EQ(step.control, kStart);  // repeated START
  step = engine.onStatus(twsr::REP_START, 0);
  EXPECT_EQ(step.data, 0xD1);  // SLA+R
  step = engine.onStatus(twsr::MR_SLA_ACK, 0);
  EXPECT_EQ(step.control, kNextAck);
  for (uint8_t i = 0; i < 13; ++i) {
    step = engine.onStatus(twsr::MR_DATA_ACK, static_cast<uint8_t>(0x10 + i));
    EXPECT_EQ(step.control, i < 12 ? kNextAck : kNext) << "byte " << int(i);
    EXPECT_FALSE(step.isFinished);
  }
  step = engine.onStatus(twsr::MR_DATA_NACK, 0x1D);
  EXPECT_EQ(step.control, kStop);
  EXPECT_TRUE(step.isFinished);
  EXPECT_EQ(engine.status(), TwiStatus::Done);
  EXPECT_EQ(engine.receivedLength(), 14);
  for (uint8_t i = 0; i < 14; ++i) {
    EXPECT_EQ(rx[i], 0x10 + i);
  }
}

TEST(TwiEngineTest, WriteOnlyEndsWithStop) {
  TwiEngine engine;
  const uint8_t tx[2] = {0x6B, 0x01};
  ASSERT_EQ(engine.begin(0x68, tx, 2, nullptr, 0), kStart);
  EXPECT_EQ(engine.onStatus(twsr::START, 0).data, 0xD0);
  EXPECT_EQ(engine.onStatus(twsr::MT_SLA_ACK, 0).data, 0x6B);
  EXPECT_EQ(engine.onStatus(twsr::MT_DATA_ACK, 0).data, 0x01);
  const TwiStep last = engine.onStatus(twsr::MT_DATA_ACK, 0);
  EXPECT_EQ(last.control, kStop);
  EXPECT_TRUE(last.isFinished);
  EXPECT_EQ(engine.status(), TwiStatus::Done);
  EXPECT_EQ(engine.sentLength(), 2);
}

TEST(TwiEngineTest, SingleByteReadIsNotAcknowledged) {
  TwiEngine engine;
  uint8_t rx[1] = {};
  ASSERT_EQ(engine.begin(0x68, nullptr, 0, rx, 1), kStart);
  EXPECT_EQ(engine.onStatus(twsr::START, 0).data, 0xD1);  // no write phase: SLA+R at once
  EXPECT_EQ(engine.onStatus(twsr::MR_SLA_ACK, 0).control, kNext);
  EXPECT_EQ(engine.onStatus(twsr::MR_DATA_NACK, 0x68).control, kStop);
  EXPECT_EQ(rx[0], 0x68);
  EXPECT_EQ(engine.status(), TwiStatus::Done);
}

TEST(TwiEngineTest, PrescalerBitsOfTwsrAreIgnored) {
  TwiEngine engine;
  const uint8_t tx[1] = {0x75};
  engine.begin(0x68, tx, 1, nullptr, 0);
  EXPECT_EQ(engine.onStatus(twsr::START | 0x03, 0).data, 0xD0);
  EXPECT_EQ(engine.onStatus(twsr::MT_SLA_ACK | 0x01, 0).data, 0x75);
}

struct ErrorCase {
  uint8_t twsrAtFailure;
  bool failsInReadPhase;
  TwiStatus expected;
  uint8_t control;
};

void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << "twsr 0x" << std::hex << int(c.twsrAtFailure) << (c.failsInReadPhase ? " read" : " write");
}

class TwiEngineErrorTest : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(TwiEngineErrorTest, EndsWithTheErrorAndCountsIt) {
  const ErrorCase c = GetParam();
  TwiEngine engine;
  const uint8_t tx[2] = {0x19, 0x04};
  uint8_t rx[4] = {};
  engine.begin(0x68, tx, 2, rx, 4);
  engine.onStatus(twsr::START, 0);
  if (c.failsInReadPhase) {
    engine.onStatus(twsr::MT_SLA_ACK, 0);
    engine.onStatus(twsr::MT_DATA_ACK, 0);
    engine.onStatus(twsr::MT_DATA_ACK, 0);
    engine.onStatus(twsr::REP_START, 0);
  }
  const TwiStep step = engine.onStatus(c.twsrAtFailure, 0);
  EXPECT_EQ(step.control, c.control);
  EXPECT_TRUE(step.isFinished);
  EXPECT_EQ(engine.status(), c.expected);
  const drivers::TwiErrors errors = engine.errors();
  EXPECT_EQ(errors.addressNacks, c.expected == TwiStatus::AddressNack ? 1 : 0);
  EXPECT_EQ(errors.dataNacks, c.expected == TwiStatus::DataNack ? 1 : 0);
  EXPECT_EQ(errors.arbitrationLosses, c.expected == TwiStatus::ArbitrationLost ? 1 : 0);
  EXPECT_EQ(errors.busErrors, c.expected == TwiStatus::BusError ? 1 : 0);
  EXPECT_FALSE(step.control & avr::twcr::kTwie);  // no interrupts after the end
  // A new transaction can start right away.
  EXPECT_EQ(engine.begin(0x68, tx, 1, nullptr, 0), kStart);
}

INSTANTIATE_TEST_SUITE_P(
    AllFailures, TwiEngineErrorTest,
    ::testing::Values(ErrorCase{twsr::MT_SLA_NACK, false, TwiStatus::AddressNack, kStop},
                      ErrorCase{twsr::MR_SLA_NACK, true, TwiStatus::AddressNack, kStop},
                      ErrorCase{twsr::ARB_LOST, false, TwiStatus::ArbitrationLost, kRelease},
                      ErrorCase{twsr::ARB_LOST, true, TwiStatus::ArbitrationLost, kRelease},
                      ErrorCase{twsr::BUS_ERROR, false, TwiStatus::BusError, kStop},
                      ErrorCase{twsr::BUS_ERROR, true, TwiStatus::BusError, kStop},
                      ErrorCase{0xA8, false, TwiStatus::BusError, kStop}));  // slave code

TEST(TwiEngineTest, NackOnADataByteMidTransferIsADataNack) {
  TwiEngine engine;
  const uint8_t tx[5] = {0x19, 0x04, 0x03, 0x08, 0x08};
  engine.begin(0x68, tx, 5, nullptr, 0);
  engine.onStatus(twsr::START, 0);
  engine.onStatus(twsr::MT_SLA_ACK, 0);   // sends 0x19
  engine.onStatus(twsr::MT_DATA_ACK, 0);  // sends 0x04
  const TwiStep step = engine.onStatus(twsr::MT_DATA_NACK, 0);
  EXPECT_EQ(step.control, kStop);
  EXPECT_EQ(engine.status(), TwiStatus::DataNack);
  EXPECT_EQ(engine.sentLength(), 2);
  EXPECT_EQ(engine.errors().dataNacks, 1);
}

TEST(TwiEngineTest, DataNackCodeRightAfterTheAddressMeansTheDeviceIsAbsent) {
  // simavr 1.6 answers an unacknowledged SLA+W with 0x30 instead of 0x20.
  TwiEngine engine;
  const uint8_t tx[1] = {0x75};
  engine.begin(0x68, tx, 1, nullptr, 0);
  engine.onStatus(twsr::START, 0);
  const TwiStep step = engine.onStatus(twsr::MT_DATA_NACK, 0);
  EXPECT_EQ(step.control, kStop);
  EXPECT_EQ(engine.status(), TwiStatus::AddressNack);
  EXPECT_EQ(engine.sentLength(), 0);
}

TEST(TwiEngineTest, RefusesWhileBusyAndEmptyTransactions) {
  TwiEngine engine;
  const uint8_t tx[1] = {0x75};
  EXPECT_EQ(engine.begin(0x68, tx, 0, nullptr, 0), 0);
  EXPECT_EQ(engine.status(), TwiStatus::Idle);
  ASSERT_EQ(engine.begin(0x68, tx, 1, nullptr, 0), kStart);
  EXPECT_EQ(engine.begin(0x68, tx, 1, nullptr, 0), 0);
}

TEST(TwiEngineTest, TimeoutAbortCountsOnceAndOnlyWhenBusy) {
  TwiEngine engine;
  const uint8_t tx[1] = {0x75};
  engine.abort(TwiStatus::Timeout);
  EXPECT_EQ(engine.status(), TwiStatus::Idle);
  engine.begin(0x68, tx, 1, nullptr, 0);
  engine.onStatus(twsr::START, 0);
  engine.abort(TwiStatus::Timeout);
  engine.abort(TwiStatus::Timeout);
  EXPECT_EQ(engine.status(), TwiStatus::Timeout);
  EXPECT_EQ(engine.errors().timeouts, 1);
  engine.countReset(true);
  EXPECT_EQ(engine.errors().peripheralResets, 1);
  EXPECT_EQ(engine.errors().busClears, 1);
  // A late interrupt of the abandoned transaction is only released.
  const TwiStep late = engine.onStatus(twsr::MT_SLA_ACK, 0);
  EXPECT_EQ(late.control, kRelease);
  EXPECT_FALSE(late.writesData);
  EXPECT_EQ(engine.spuriousInterrupts(), 1);
  EXPECT_EQ(engine.status(), TwiStatus::Timeout);
}

TEST(TwiTimingTest, BitsAndTimeoutsAt400Khz) {
  EXPECT_EQ(drivers::twiTransactionBits(1, 14), 156);
  EXPECT_EQ(drivers::twiTransactionBits(1, 1), 39);
  EXPECT_EQ(drivers::twiTransactionBits(5, 0), 56);
  EXPECT_EQ(drivers::twiTransactionBits(0, 1), 20);
  EXPECT_EQ(drivers::twiWireCycles(1, 14, 400000UL), 156U * 40U);              // 390 us
  EXPECT_EQ(drivers::twiTimeoutCycles(1, 14, 400000UL), 2U * 6240U + 16000U);  // 1.78 ms
  EXPECT_EQ(drivers::twiTimeoutCycles(1, 1, 400000UL), 19120U);                // 1.195 ms
  EXPECT_EQ(drivers::twiWireCycles(1, 14, 100000UL), 156U * 160U);             // 1.56 ms
}

// A device that ACKs everything and answers reads with an incrementing counter.
class EchoDevice : public host::TwiDevice {
 public:
  bool onAddress(bool isRead) override {
    addresses.push_back(isRead);
    return true;
  }
  bool onWrite(uint8_t byte) override {
    written.push_back(byte);
    return true;
  }
  uint8_t onRead(bool isLast) override {
    lastFlags.push_back(isLast);
    return next++;
  }
  void onStop() override { ++stops; }
  std::vector<bool> addresses;
  std::vector<uint8_t> written;
  std::vector<bool> lastFlags;
  uint8_t next = 0x40;
  int stops = 0;
};

class TwiBusTest : public ::testing::Test {
 protected:
  void SetUp() override { clock::reset(); }
};

TEST_F(TwiBusTest, RoutesByAddressAndTakesTheWireTime) {
  host::TwiBus bus;
  EchoDevice device;
  bus.attach(0x68, &device);
  const uint8_t tx[1] = {0x3B};
  uint8_t rx[3] = {};
  ASSERT_TRUE(bus.start(0x68, tx, 1, rx, 3));
  EXPECT_FALSE(bus.start(0x68, tx, 1, rx, 3));  // busy
  EXPECT_EQ(bus.poll(), TwiStatus::Busy);
  clock::advanceCycles(drivers::twiWireCycles(1, 3, 400000UL));
  EXPECT_EQ(bus.poll(), TwiStatus::Done);
  EXPECT_EQ(device.addresses, (std::vector<bool>{false, true}));
  EXPECT_EQ(device.written, std::vector<uint8_t>{0x3B});
  EXPECT_EQ(device.lastFlags, (std::vector<bool>{false, false, true}));
  EXPECT_EQ(device.stops, 1);
  EXPECT_EQ(rx[0], 0x40);
  EXPECT_EQ(rx[2], 0x42);
  ASSERT_EQ(bus.log().size(), 1U);
  EXPECT_EQ(bus.log()[0].read, (std::vector<uint8_t>{0x40, 0x41, 0x42}));
  EXPECT_EQ(bus.log()[0].result, TwiStatus::Done);
}

// A long native or SIL run makes ~1000 transactions a simulated second: the log keeps only the
// latest, so memory stays flat (it grew without bound before, 25 KB per simulated second).
TEST_F(TwiBusTest, LogKeepsOnlyTheLatestTransactions) {
  host::TwiBus bus;
  EchoDevice device;
  bus.attach(0x68, &device);
  const std::size_t total = host::TwiBus::kDefaultLogLimit * 3 + 7;
  for (std::size_t i = 0; i < total; ++i) {
    const uint8_t tx[1] = {static_cast<uint8_t>(i)};
    uint8_t rx[1] = {};
    ASSERT_TRUE(bus.start(0x68, tx, 1, rx, 1));
    clock::advanceCycles(drivers::twiWireCycles(1, 1, 400000UL));
    ASSERT_EQ(bus.poll(), TwiStatus::Done);
  }
  EXPECT_EQ(bus.transactionCount(), total);
  ASSERT_EQ(bus.log().size(), host::TwiBus::kDefaultLogLimit);
  EXPECT_EQ(bus.log().back().written, std::vector<uint8_t>{static_cast<uint8_t>(total - 1)});
  EXPECT_EQ(bus.log().back().result, TwiStatus::Done);
  EXPECT_EQ(bus.log().front().written,
            std::vector<uint8_t>{static_cast<uint8_t>(total - host::TwiBus::kDefaultLogLimit)});
  bus.setLogLimit(2);
  ASSERT_EQ(bus.log().size(), 2U);
  EXPECT_EQ(bus.log().back().written, std::vector<uint8_t>{static_cast<uint8_t>(total - 1)});
  bus.setLogLimit(0);
  const uint8_t tx[1] = {0x3B};
  uint8_t rx[1] = {};
  ASSERT_TRUE(bus.start(0x68, tx, 1, rx, 1));
  clock::advanceCycles(drivers::twiWireCycles(1, 1, 400000UL));
  EXPECT_EQ(bus.poll(), TwiStatus::Done);
  EXPECT_TRUE(bus.log().empty());
  EXPECT_EQ(bus.transactionCount(), total + 1);
}

TEST_F(TwiBusTest, NobodyAtTheAddressIsAnAddressNack) {
  host::TwiBus bus;
  const uint8_t tx[1] = {0x75};
  uint8_t rx[1] = {};
  ASSERT_TRUE(bus.start(0x69, tx, 1, rx, 1));
  clock::advanceCycles(drivers::twiWireCycles(1, 0, 400000UL));
  EXPECT_EQ(bus.poll(), TwiStatus::AddressNack);
  EXPECT_EQ(bus.errors().addressNacks, 1);
}

TEST_F(TwiBusTest, StalledBusTimesOutWithAResetAndNeverHangs) {
  host::TwiBus bus;
  EchoDevice device;
  bus.attach(0x68, &device);
  bus.setStalled(true);
  const uint8_t tx[1] = {0x3B};
  uint8_t rx[14] = {};
  ASSERT_TRUE(bus.start(0x68, tx, 1, rx, 14));
  const uint32_t bound = drivers::twiTimeoutCycles(1, 14, 400000UL);
  clock::advanceCycles(bound);
  EXPECT_EQ(bus.poll(), TwiStatus::Busy);
  clock::advanceCycles(1);
  EXPECT_EQ(bus.poll(), TwiStatus::Timeout);
  EXPECT_EQ(bus.errors().timeouts, 1);
  EXPECT_EQ(bus.errors().peripheralResets, 1);
  EXPECT_TRUE(device.written.empty());
  EXPECT_TRUE(bus.start(0x68, tx, 1, rx, 14));  // the next one may start
}

TEST_F(TwiBusTest, InjectedArbitrationLossAndBusError) {
  host::TwiBus bus;
  EchoDevice device;
  bus.attach(0x68, &device);
  const uint8_t tx[1] = {0x3B};
  bus.injectArbitrationLoss();
  bus.start(0x68, tx, 1, nullptr, 0);
  clock::advanceCycles(1000);
  EXPECT_EQ(bus.poll(), TwiStatus::ArbitrationLost);
  bus.injectBusError();
  bus.start(0x68, tx, 1, nullptr, 0);
  clock::advanceCycles(1000);
  EXPECT_EQ(bus.poll(), TwiStatus::BusError);
  bus.start(0x68, tx, 1, nullptr, 0);
  clock::advanceCycles(1000);
  EXPECT_EQ(bus.poll(), TwiStatus::Done);
  EXPECT_EQ(bus.errors().arbitrationLosses, 1);
  EXPECT_EQ(bus.errors().busErrors, 1);
  EXPECT_EQ(device.written, std::vector<uint8_t>{0x3B});  // only the last one reached it
}

}  // namespace
