// tests/unit/drivers/cc1200_test.cpp — CC1200 codecs, exact bus bytes (mock) and behaviour (fake).
// SPDX-License-Identifier: Apache-2.0
#include "drivers/cc1200/cc1200.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdint.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "drivers/cc1200/cc1200_regs.hpp"
#include "drivers/host/cc1200_fake.hpp"
#include "tests/mocks/spi_mock.hpp"

namespace {

namespace cc = drivers::cc1200;
using drivers::Cc1200Error;
using ::testing::_;
using ::testing::AnyNumber;
using ::testing::InSequence;
using ::testing::Return;

// ---------------------------------------------------------------------------------------------
// Plain part: codecs and the configuration table.

struct HeaderCase {
  bool isRead;
  bool isBurst;
  uint8_t address;
  uint8_t expected;
};

TEST(Cc1200Regs, HeaderByteEncodesReadBurstAndAddress) {
  // hardware.md 1.1: write = addr, burst write = 0x40 | addr, read = 0x80 | addr, burst read =
  // 0xC0 | addr; 0x2F escapes to the extended space, 0x3F is the FIFO.
  const HeaderCase cases[] = {
      {false, false, 0x03, 0x03}, {false, true, 0x03, 0x43},  {true, false, 0x03, 0x83},
      {true, true, 0x03, 0xC3},   {true, false, 0x2F, 0xAF},  {false, false, 0x2F, 0x2F},
      {true, true, 0x2F, 0xEF},   {false, false, 0x3F, 0x3F}, {false, true, 0x3F, 0x7F},
      {true, false, 0x3F, 0xBF},  {true, true, 0x3F, 0xFF},
  };
  for (const HeaderCase& c : cases) {
    EXPECT_EQ(cc::header(c.isRead, c.isBurst, c.address), c.expected) << int(c.address);
  }
}

TEST(Cc1200Regs, RegisterAddressesSplitIntoSpaceAndByte) {
  EXPECT_FALSE(cc::isExtended(cc::Register::PKT_LEN));
  EXPECT_EQ(cc::addressOf(cc::Register::PKT_LEN), 0x2E);
  EXPECT_TRUE(cc::isExtended(cc::Register::MARCSTATE));
  EXPECT_EQ(cc::addressOf(cc::Register::MARCSTATE), 0x73);
  EXPECT_EQ(cc::addressOf(cc::Register::PARTNUMBER), 0x8F);
  EXPECT_EQ(cc::addressOf(cc::Register::NUM_RXBYTES), 0xD7);
}

struct StatusCase {
  uint8_t status;
  bool isReady;
  cc::ChipState state;
};

TEST(Cc1200Regs, StatusByteDecodesChipReadyAndState) {
  const StatusCase cases[] = {
      {0x00, true, cc::ChipState::Idle},        {0x10, true, cc::ChipState::Rx},
      {0x20, true, cc::ChipState::Tx},          {0x30, true, cc::ChipState::FastTxReady},
      {0x40, true, cc::ChipState::Calibrate},   {0x50, true, cc::ChipState::Settling},
      {0x60, true, cc::ChipState::RxFifoError}, {0x70, true, cc::ChipState::TxFifoError},
      {0x80, false, cc::ChipState::Idle},       {0x8F, false, cc::ChipState::Idle},
      {0x1F, true, cc::ChipState::Rx},  // bits 3:0 reserved, ignored
  };
  for (const StatusCase& c : cases) {
    EXPECT_EQ(cc::isChipReady(c.status), c.isReady) << int(c.status);
    EXPECT_EQ(cc::chipStateOf(c.status), c.state) << int(c.status);
    EXPECT_EQ(cc::statusByte(c.isReady, c.state), c.status & 0xF0);
  }
}

TEST(Cc1200Regs, MarcStateIgnoresTwoPinBits) {
  EXPECT_EQ(cc::marcStateOf(0x41), cc::MarcState::Idle);  // reset value in SmartRF exports
  EXPECT_EQ(cc::marcStateOf(0x6D), cc::MarcState::Rx);
  EXPECT_EQ(cc::marcStateOf(0x11), cc::MarcState::RxFifoErr);
  EXPECT_EQ(cc::marcStateOf(0x36), cc::MarcState::TxFifoErr);
}

struct RssiCase {
  uint8_t rssi1;
  uint8_t rssi0;
  int16_t sixteenths;
  int8_t dbm;
};

TEST(Cc1200Regs, RssiConvertsTwelveBitTwosComplement) {
  // RSSI1 = bits 11:4, RSSI0 bits 6:3 = bits 3:0, 0.0625 dB per LSB (hardware.md 1.12).
  const RssiCase cases[] = {
      {0x00, 0x01, 0, 0},         // 0 dBm
      {0xAE, 0x41, -1304, -82},   // -81.5 dBm: 0xAE8
      {0xA5, 0x01, -1456, -91},   // the carrier-sense threshold
      {0xBE, 0x01, -1056, -66},   // the seed paper's RSS at 10 cm
      {0xFF, 0x79, -1, -1},       // -0.0625 dBm rounds down
      {0x7F, 0x79, 2047, 127},    // largest
      {0x80, 0x01, -2048, -128},  // smallest
      {0x05, 0x47, 88, 5},        // +5.5 dBm: 0x058
  };
  for (const RssiCase& c : cases) {
    EXPECT_EQ(cc::rssiSixteenthsDbm(c.rssi1, c.rssi0), c.sixteenths) << int(c.rssi1);
    EXPECT_EQ(cc::rssiDbm(c.rssi1, c.rssi0), c.dbm) << int(c.rssi1);
  }
}

struct FrequencyCase {
  uint32_t hz;
  uint32_t word;
  uint8_t bandSelect;
  uint8_t loDivider;
};

TEST(Cc1200Regs, FrequencyWordForFortyMegahertzCrystal) {
  // Examples derived in hardware.md 1.13.
  const FrequencyCase cases[] = {
      {433920000UL, 0x56C8B4, 0x4, 8}, {434000000UL, 0x56CCCD, 0x4, 8},
      {433050000UL, 0x569C29, 0x4, 8}, {434790000UL, 0x56F53F, 0x4, 8},
      {868000000UL, 0x56CCCD, 0x2, 4}, {169400000UL, 0x54B333, 0xA, 20},
  };
  for (const FrequencyCase& c : cases) {
    const cc::FrequencySetting setting = cc::frequencySetting(c.hz);
    EXPECT_EQ(setting.frequencyWord, c.word) << c.hz;
    EXPECT_EQ(setting.bandSelect, c.bandSelect) << c.hz;
    EXPECT_EQ(setting.loDivider, c.loDivider) << c.hz;
    // Step 76.3 Hz in the 434 MHz band: the round trip is within half a step.
    const double back = cc::frequencyHzOf(setting.frequencyWord, setting.loDivider);
    EXPECT_LE(std::fabs(back - c.hz), 40000000.0 / 65536.0 / setting.loDivider / 2.0 + 1.0);
  }
  EXPECT_EQ(cc::frequencySetting(500000000UL).loDivider, 0);
  EXPECT_EQ(cc::frequencyHzOf(0x56CCCD, 0), 0U);
}

uint8_t tableValue(cc::Register reg) {
  for (uint8_t i = 0; i < cc::kConfiguration434Count; ++i) {
    if (cc::kConfiguration434[i].address == static_cast<uint16_t>(reg)) {
      return cc::kConfiguration434[i].value;
    }
  }
  ADD_FAILURE() << "register 0x" << std::hex << static_cast<uint16_t>(reg) << " not in table";
  return 0;
}

TEST(Cc1200Regs, ConfigurationGivesDocumentedRadioParameters) {
  const double xoscHz = 40e6;
  // Frequency and band.
  const uint32_t word = (uint32_t{tableValue(cc::Register::FREQ2)} << 16) |
                        (uint32_t{tableValue(cc::Register::FREQ1)} << 8) |
                        tableValue(cc::Register::FREQ0);
  const cc::FrequencySetting setting = cc::frequencySetting(cc::kConfiguredFrequencyHz);
  EXPECT_EQ(word, setting.frequencyWord);
  EXPECT_EQ(tableValue(cc::Register::FS_CFG), 0x10 | setting.bandSelect);
  // 2-GFSK, deviation ~20 kHz.
  const uint8_t modcfg = tableValue(cc::Register::MODCFG_DEV_E);
  EXPECT_EQ((modcfg >> 3) & 0x07, 1);
  const int devE = modcfg & 0x07;
  const double deviationHz =
      (256.0 + tableValue(cc::Register::DEVIATION_M)) * std::pow(2.0, devE) * xoscHz / 4194304.0;
  EXPECT_NEAR(deviationHz, 20000.0, 50.0);
  // 38.4 ksym/s.
  const uint8_t rate2 = tableValue(cc::Register::SYMBOL_RATE2);
  const double mantissa = ((rate2 & 0x0F) << 16) | (tableValue(cc::Register::SYMBOL_RATE1) << 8) |
                          tableValue(cc::Register::SYMBOL_RATE0);
  const double symbolRate =
      (1048576.0 + mantissa) * std::pow(2.0, rate2 >> 4) * xoscHz / std::pow(2.0, 39);
  EXPECT_NEAR(symbolRate, 38400.0, 1.0);
  // RX filter 104.2 kHz, wider than Carson's rule plus crystal tolerance.
  const uint8_t chanBw = tableValue(cc::Register::CHAN_BW);
  const double adcDecimation = (chanBw >> 6) == 0 ? 12.0 : ((chanBw >> 6) == 1 ? 24.0 : 48.0);
  const double rxBandwidthHz = xoscHz / (adcDecimation * (chanBw & 0x3F) * 2.0);
  EXPECT_NEAR(rxBandwidthHz, 104167.0, 1.0);
  EXPECT_GT(rxBandwidthHz, 2.0 * deviationHz + symbolRate + 2.0 * 20e-6 * 434e6);
  // +14 dBm.
  const int paPowerRamp = tableValue(cc::Register::PA_CFG1) & 0x3F;
  EXPECT_EQ((paPowerRamp + 1) / 2 - 18, 14);
  // Packets: variable length, CRC-16, appended status, no autoflush, PKT_LEN fits the FIFO.
  EXPECT_EQ((tableValue(cc::Register::PKT_CFG0) >> 5) & 0x03, 1);
  EXPECT_EQ((tableValue(cc::Register::PKT_CFG1) >> 1) & 0x03, 1);
  EXPECT_EQ(tableValue(cc::Register::PKT_CFG1) & 0x01, 1);
  EXPECT_EQ(tableValue(cc::Register::FIFO_CFG) & 0x80, 0);
  EXPECT_EQ(tableValue(cc::Register::PKT_LEN), 125);
  EXPECT_EQ(1 + tableValue(cc::Register::PKT_LEN) + 2, 128);
  // GPIO0 = PKT_SYNC_RXTX; the RSSI offset and CS threshold.
  EXPECT_EQ(tableValue(cc::Register::IOCFG0), cc::kGpioPktSyncRxTx);
  EXPECT_EQ(static_cast<int8_t>(tableValue(cc::Register::AGC_GAIN_ADJUST)), -81);
  EXPECT_EQ(static_cast<int8_t>(tableValue(cc::Register::AGC_CS_THR)), -91);
  // Stay in RX after RX and after TX.
  EXPECT_EQ((tableValue(cc::Register::RFEND_CFG1) >> 4) & 0x03, 3);
  EXPECT_EQ((tableValue(cc::Register::RFEND_CFG0) >> 4) & 0x03, 3);
}

// ---------------------------------------------------------------------------------------------
// Template shell against the SPI mock: exact bytes on the bus.

using MockRadio = drivers::Cc1200<mocks::MockSpi<0>, mocks::MockPin<1>, mocks::MockPin<2>>;

struct BusByte {
  uint8_t mosi;
  uint8_t miso;
};

class Cc1200MockTest : public ::testing::Test {
 protected:
  Cc1200MockTest() {
    mocks::MockSpi<0>::attach(&spi_);
    mocks::MockPin<1>::attach(&cs_);
    mocks::MockPin<2>::attach(&miso_);
    ON_CALL(miso_, read()).WillByDefault(Return(false));
    EXPECT_CALL(miso_, read()).Times(AnyNumber());
    ON_CALL(spi_, takeTimeout()).WillByDefault(Return(false));
    EXPECT_CALL(spi_, takeTimeout()).Times(AnyNumber());
  }

  /// CSn low, the bytes in order, CSn high (call inside an InSequence scope).
  void expectFrame(std::initializer_list<BusByte> bytes) {
    EXPECT_CALL(cs_, reset());
    for (const BusByte& b : bytes) {
      EXPECT_CALL(spi_, transfer(b.mosi)).WillOnce(Return(b.miso));
    }
    EXPECT_CALL(cs_, set());
  }

  ::testing::StrictMock<mocks::SpiMock> spi_;
  ::testing::StrictMock<mocks::PinMock> cs_;
  ::testing::NiceMock<mocks::PinMock> miso_;
  MockRadio radio_;
};

TEST_F(Cc1200MockTest, ReadsNormalRegisterInOneFrame) {
  InSequence order;
  expectFrame({{0x83, 0x10}, {0x00, 0x06}});
  uint8_t value = 0;
  EXPECT_EQ(radio_.readRegister(cc::Register::IOCFG0, value), Cc1200Error::None);
  EXPECT_EQ(value, 0x06);
  EXPECT_EQ(radio_.lastStatus(), 0x10);
}

TEST_F(Cc1200MockTest, WritesNormalRegister) {
  InSequence order;
  expectFrame({{0x2E, 0x00}, {0x7D, 0x00}});
  EXPECT_EQ(radio_.writeRegister(cc::Register::PKT_LEN, 0x7D), Cc1200Error::None);
}

TEST_F(Cc1200MockTest, ReadsExtendedRegisterThroughEscape) {
  InSequence order;
  expectFrame({{0xAF, 0x10}, {0x73, 0x10}, {0x00, 0x6D}});
  uint8_t value = 0;
  EXPECT_EQ(radio_.readRegister(cc::Register::MARCSTATE, value), Cc1200Error::None);
  EXPECT_EQ(value, 0x6D);
}

TEST_F(Cc1200MockTest, WritesExtendedRegister) {
  InSequence order;
  expectFrame({{0x2F, 0x00}, {0x0C, 0x00}, {0x56, 0x00}});
  EXPECT_EQ(radio_.writeRegister(cc::Register::FREQ2, 0x56), Cc1200Error::None);
}

TEST_F(Cc1200MockTest, BurstReadsNormalRegisters) {
  InSequence order;
  expectFrame({{0xD3, 0x00}, {0x00, 0x8F}, {0x00, 0x75}, {0x00, 0x10}});
  uint8_t values[3] = {};
  EXPECT_EQ(radio_.readBurst(cc::Register::SYMBOL_RATE2, values, 3), Cc1200Error::None);
  EXPECT_EQ(values[0], 0x8F);
  EXPECT_EQ(values[1], 0x75);
  EXPECT_EQ(values[2], 0x10);
}

TEST_F(Cc1200MockTest, BurstWritesExtendedRegisters) {
  InSequence order;
  expectFrame({{0x6F, 0x00}, {0x0C, 0x00}, {0x56, 0x00}, {0xCC, 0x00}, {0xCD, 0x00}});
  const uint8_t values[3] = {0x56, 0xCC, 0xCD};
  EXPECT_EQ(radio_.writeBurst(cc::Register::FREQ2, values, 3), Cc1200Error::None);
}

TEST_F(Cc1200MockTest, StrobeIsOneByteAndReturnsStatus) {
  InSequence order;
  expectFrame({{0x34, 0x00}});
  uint8_t status = 0xFF;
  EXPECT_EQ(radio_.strobe(cc::Strobe::SRX, &status), Cc1200Error::None);
  EXPECT_EQ(status, 0x00);
}

TEST_F(Cc1200MockTest, ReadsRssiAsExtendedBurst) {
  InSequence order;
  expectFrame({{0xEF, 0x10}, {0x71, 0x10}, {0x00, 0xAE}, {0x00, 0x47}});
  drivers::Cc1200Rssi rssi = {};
  EXPECT_EQ(radio_.readRssi(rssi), Cc1200Error::None);
  EXPECT_EQ(rssi.sixteenthsDbm, -1304);
  EXPECT_EQ(rssi.dbm, -82);
  EXPECT_TRUE(rssi.carrierSense);
  EXPECT_TRUE(rssi.carrierSenseValid);
}

TEST_F(Cc1200MockTest, RssiNotValidOutsideRx) {
  InSequence order;
  expectFrame({{0xEF, 0x00}, {0x71, 0x00}, {0x00, 0x80}, {0x00, 0x00}});
  drivers::Cc1200Rssi rssi = {};
  EXPECT_EQ(radio_.readRssi(rssi), Cc1200Error::RssiNotValid);
}

TEST_F(Cc1200MockTest, ResetSequenceChecksPartNumber) {
  InSequence order;
  expectFrame({{0x30, 0x00}});                              // SRES
  expectFrame({{0x3D, 0x00}});                              // SNOP: ready
  expectFrame({{0xAF, 0x00}, {0x8F, 0x00}, {0x00, 0x20}});  // PARTNUMBER
  EXPECT_EQ(radio_.reset(), Cc1200Error::None);
}

TEST_F(Cc1200MockTest, ResetRejectsWrongPartNumber) {
  InSequence order;
  expectFrame({{0x30, 0x00}});
  expectFrame({{0x3D, 0x00}});
  expectFrame({{0xAF, 0x00}, {0x8F, 0x00}, {0x00, 0x55}});
  EXPECT_EQ(radio_.reset(), Cc1200Error::WrongPartNumber);
}

TEST_F(Cc1200MockTest, ChipNeverReadyTimesOutWithoutClocking) {
  EXPECT_CALL(miso_, read()).Times(MockRadio::kChipReadyPolls).WillRepeatedly(Return(true));
  EXPECT_CALL(cs_, reset()).Times(1);
  EXPECT_CALL(cs_, set()).Times(1);
  EXPECT_CALL(spi_, transfer(_)).Times(0);
  uint8_t value = 0;
  EXPECT_EQ(radio_.readRegister(cc::Register::IOCFG0, value), Cc1200Error::ChipNotReady);
}

TEST_F(Cc1200MockTest, ResetTimesOutWhenChipStaysNotReady) {
  // Ready for the SRES strobe, then SO stays high (crystal never starts).
  EXPECT_CALL(cs_, reset()).Times(AnyNumber());
  EXPECT_CALL(cs_, set()).Times(AnyNumber());
  EXPECT_CALL(miso_, read()).WillOnce(Return(false)).WillRepeatedly(Return(true));
  EXPECT_CALL(spi_, transfer(0x30)).WillOnce(Return(0x00));
  EXPECT_EQ(radio_.reset(), Cc1200Error::ChipNotReady);
}

TEST_F(Cc1200MockTest, ResetTimesOutWhenStatusKeepsChipRdynSet) {
  EXPECT_CALL(cs_, reset()).Times(AnyNumber());
  EXPECT_CALL(cs_, set()).Times(AnyNumber());
  EXPECT_CALL(spi_, transfer(0x30)).WillOnce(Return(0x00));
  EXPECT_CALL(spi_, transfer(0x3D)).Times(MockRadio::kResetReadyPolls).WillRepeatedly(Return(0x80));
  EXPECT_EQ(radio_.reset(), Cc1200Error::ChipNotReady);
}

TEST_F(Cc1200MockTest, GarbageStatusAbortsTheFrame) {
  // SO stuck high clocks in 0xFF: CHIP_RDYn set in the header's status byte.
  InSequence order;
  expectFrame({{0xAF, 0xFF}});
  uint8_t value = 0;
  EXPECT_EQ(radio_.readRegister(cc::Register::PARTNUMBER, value), Cc1200Error::BadStatus);
}

TEST_F(Cc1200MockTest, SpiTimeoutIsReported) {
  InSequence order;
  expectFrame({{0x3D, 0xFF}});
  EXPECT_CALL(spi_, takeTimeout()).WillOnce(Return(true));
  uint8_t status = 0;
  EXPECT_EQ(radio_.readStatus(status), Cc1200Error::SpiTimeout);
}

TEST_F(Cc1200MockTest, RxFifoOverflowInStatusByteIsRecovered) {
  InSequence order;
  expectFrame({{0x3D, 0x60}});  // SNOP: RX FIFO error
  expectFrame({{0x3A, 0x60}});  // SFRX, accepted in the error state
  expectFrame({{0x36, 0x00}});  // SIDLE
  expectFrame({{0x3D, 0x00}});  // IDLE reached
  expectFrame({{0x3A, 0x00}});  // SFRX
  expectFrame({{0x34, 0x00}});  // SRX
  expectFrame({{0x3D, 0x10}});  // RX reached
  EXPECT_EQ(radio_.poll(), Cc1200Error::RxFifoOverflow);
  EXPECT_EQ(radio_.counters().rxOverflows, 1);
}

TEST_F(Cc1200MockTest, TxFifoErrorInStatusByteIsRecovered) {
  InSequence order;
  expectFrame({{0x3D, 0x70}});  // SNOP: TX FIFO error
  expectFrame({{0x3B, 0x70}});  // SFTX
  expectFrame({{0x36, 0x00}});  // SIDLE
  expectFrame({{0x3D, 0x00}});
  expectFrame({{0x3B, 0x00}});  // SFTX
  expectFrame({{0x34, 0x00}});  // SRX
  expectFrame({{0x3D, 0x10}});
  EXPECT_EQ(radio_.poll(), Cc1200Error::TxFifoUnderflow);
  EXPECT_EQ(radio_.counters().txUnderflows, 1);
}

TEST_F(Cc1200MockTest, TransmitWritesLengthAndPayloadThenStx) {
  InSequence order;
  expectFrame({{0x3D, 0x10}});                              // status: RX
  expectFrame({{0xAF, 0x10}, {0xD6, 0x10}, {0x00, 0x00}});  // NUM_TXBYTES = 0
  expectFrame({{0x7F, 0x10}, {0x02, 0x10}, {0xAB, 0x10}, {0xCD, 0x10}});
  expectFrame({{0x35, 0x10}});  // STX
  expectFrame({{0x3D, 0x20}});  // now TX
  const uint8_t payload[2] = {0xAB, 0xCD};
  EXPECT_EQ(radio_.transmit(payload, 2), Cc1200Error::None);
  EXPECT_TRUE(radio_.isTransmitting());
}

TEST_F(Cc1200MockTest, OversizePacketIsRejectedWithoutBusTraffic) {
  EXPECT_CALL(spi_, transfer(_)).Times(0);
  EXPECT_CALL(cs_, reset()).Times(0);
  const std::vector<uint8_t> payload(cc::kMaxTxPayloadBytes + 1, 0x5A);
  EXPECT_EQ(radio_.transmit(payload.data(), static_cast<uint8_t>(payload.size())),
            Cc1200Error::PacketTooLong);
}

TEST_F(Cc1200MockTest, TransmitTimesOutWhenChipStaysInRx) {
  // A chip that ignores STX: it stays in RX until SIDLE, then obeys SRX again.
  EXPECT_CALL(cs_, reset()).Times(AnyNumber());
  EXPECT_CALL(cs_, set()).Times(AnyNumber());
  uint8_t state = 0x10;
  EXPECT_CALL(spi_, transfer(_)).WillRepeatedly([&state](uint8_t byte) -> uint8_t {
    if (byte == 0x36) {
      state = 0x00;
    } else if (byte == 0x34) {
      state = 0x10;
    }
    return state;
  });
  const uint8_t payload[1] = {7};
  EXPECT_EQ(radio_.transmit(payload, 1), Cc1200Error::StateTimeout);
  EXPECT_FALSE(radio_.isTransmitting());
}

TEST_F(Cc1200MockTest, PartialPacketIsKeptUntilComplete) {
  InSequence order;
  // First call: 5 bytes of a 10-byte packet have arrived; the length byte is taken and kept.
  expectFrame({{0xAF, 0x10}, {0xD7, 0x10}, {0x00, 0x05}});
  expectFrame({{0xBF, 0x10}, {0x00, 0x0A}});
  // Second call: 12 bytes wait (10 payload + 2 status after the taken length byte).
  expectFrame({{0xAF, 0x10}, {0xD7, 0x10}, {0x00, 0x0C}});
  EXPECT_CALL(cs_, reset());
  EXPECT_CALL(spi_, transfer(0xFF)).WillOnce(Return(0x10));
  for (uint8_t i = 0; i < 10; ++i) {
    EXPECT_CALL(spi_, transfer(0x00)).WillOnce(Return(i)).RetiresOnSaturation();
  }
  EXPECT_CALL(spi_, transfer(0x00)).WillOnce(Return(0xC0)).RetiresOnSaturation();  // -64 dBm
  EXPECT_CALL(spi_, transfer(0x00)).WillOnce(Return(0x85)).RetiresOnSaturation();  // CRC ok, 5
  EXPECT_CALL(cs_, set());
  drivers::Cc1200Packet packet = {};
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::NoPacket);
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(packet.length, 10);
  EXPECT_EQ(packet.payload[9], 9);
  EXPECT_EQ(packet.rssiDbm, -64);
  EXPECT_EQ(packet.lqi, 5);
  EXPECT_TRUE(packet.crcOk);
}

// Every length byte the RX FIFO cannot hold with its status bytes: 126 is the first (1 + 126 +
// 2 = 129 > 128 FIFO bytes: a driver one byte too lax would wait for ever for the last byte).
class Cc1200BadLengthTest : public Cc1200MockTest, public ::testing::WithParamInterface<uint8_t> {};

TEST_P(Cc1200BadLengthTest, BadLengthByteFlushesAndRestartsRx) {
  InSequence order;
  expectFrame({{0xAF, 0x10}, {0xD7, 0x10}, {0x00, 0x10}});
  expectFrame({{0xBF, 0x10}, {0x00, GetParam()}});  // > 125
  expectFrame({{0x3A, 0x10}});                      // SFRX (ignored in RX)
  expectFrame({{0x36, 0x10}});                      // SIDLE
  expectFrame({{0x3D, 0x00}});
  expectFrame({{0x3A, 0x00}});  // SFRX
  expectFrame({{0x34, 0x00}});  // SRX
  expectFrame({{0x3D, 0x10}});
  drivers::Cc1200Packet packet = {};
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::BadLength);
  EXPECT_EQ(radio_.counters().badLengths, 1);
}

INSTANTIATE_TEST_SUITE_P(AboveTheFifo, Cc1200BadLengthTest,
                         ::testing::Values(uint8_t{cc::kMaxRxPayloadBytes + 1}, uint8_t{200},
                                           uint8_t{255}));

TEST_F(Cc1200MockTest, GpioInterruptOnlySetsAFlag) {
  EXPECT_CALL(spi_, transfer(_)).Times(0);
  EXPECT_CALL(cs_, reset()).Times(0);
  radio_.onGpioInterrupt();
  EXPECT_FALSE(radio_.isPacketLikely());  // poll() turns the flag into a hint
}

// ---------------------------------------------------------------------------------------------
// Template shell against the register-level fake: behaviour.

using FakeRadio =
    drivers::Cc1200<host::FakeCc1200Spi<0>, host::FakeCc1200Cs<0>, host::FakeCc1200Miso<0>>;

class Cc1200FakeTest : public ::testing::Test {
 protected:
  Cc1200FakeTest() {
    host::attachCc1200Fake<0>(&fake_);
    fake_.setGpio0Listener([this](bool level) {
      if (!level) {
        radio_.onGpioInterrupt();  // INT2 on the falling edge
      }
    });
  }
  ~Cc1200FakeTest() override { host::attachCc1200Fake<0>(nullptr); }

  void bringUp() {
    FakeRadio::initializePins();
    ASSERT_EQ(radio_.reset(), Cc1200Error::None);
    ASSERT_EQ(radio_.configure(), Cc1200Error::None);
    ASSERT_EQ(radio_.startRx(), Cc1200Error::None);
    ASSERT_EQ(fake_.state(), host::FakeRadioState::Rx);
  }

  void sendAndComplete(const std::vector<uint8_t>& payload) {
    ASSERT_EQ(radio_.transmit(payload.data(), static_cast<uint8_t>(payload.size())),
              Cc1200Error::None);
    ASSERT_EQ(fake_.state(), host::FakeRadioState::Tx);
    ASSERT_TRUE(fake_.completeTransmission());
    ASSERT_EQ(radio_.poll(), Cc1200Error::None);
    ASSERT_TRUE(radio_.takeTransmitDone());
  }

  static std::vector<uint8_t> pattern(std::size_t length) {
    std::vector<uint8_t> bytes(length);
    for (std::size_t i = 0; i < length; ++i) {
      bytes[i] = static_cast<uint8_t>(i * 7 + 1);
    }
    return bytes;
  }

  host::Cc1200Fake fake_;
  FakeRadio radio_;
};

TEST_F(Cc1200FakeTest, ResetWaitsForCrystalAndReadsPartNumber) {
  fake_.setCrystalStartReads(200);
  FakeRadio::initializePins();
  EXPECT_EQ(radio_.reset(), Cc1200Error::None);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Idle);
  EXPECT_EQ(fake_.strobeCount(cc::Strobe::SRES), 1U);
  EXPECT_EQ(fake_.ignoredBytes(), 0U);
}

TEST_F(Cc1200FakeTest, ResetTimesOutWhenCrystalNeverStarts) {
  fake_.setCrystalStartReads(UINT32_MAX);
  FakeRadio::initializePins();
  EXPECT_EQ(radio_.reset(), Cc1200Error::ChipNotReady);
}

TEST_F(Cc1200FakeTest, ConfigurationInTheChipMatchesTheTable) {
  bringUp();
  for (uint8_t i = 0; i < cc::kConfiguration434Count; ++i) {
    const cc::RegisterSetting& setting = cc::kConfiguration434[i];
    EXPECT_EQ(fake_.registerValue(static_cast<cc::Register>(setting.address)), setting.value)
        << "register 0x" << std::hex << setting.address;
  }
  // A register the table leaves alone keeps its reset value.
  EXPECT_EQ(fake_.registerValue(cc::Register::PA_CFG0), 0x00);
  EXPECT_FALSE(fake_.gpio0());  // PKT_SYNC_RXTX idles low
}

TEST_F(Cc1200FakeTest, ConfigurationReadBackMismatchIsReported) {
  FakeRadio::initializePins();
  ASSERT_EQ(radio_.reset(), Cc1200Error::None);
  // MARCSTATE is read-only: the write has no effect and the read-back differs.
  static const cc::RegisterSetting table[] = {
      {static_cast<uint16_t>(cc::Register::IOCFG0), 0x06},
      {static_cast<uint16_t>(cc::Register::MARCSTATE), 0x0D},
  };
  EXPECT_EQ(radio_.configure(table, 2), Cc1200Error::ConfigMismatch);
}

TEST_F(Cc1200FakeTest, StartRxToleratesCalibrationTime) {
  fake_.setCalibrationStatusReads(50);
  bringUp();
}

TEST_F(Cc1200FakeTest, StartRxTimesOutWhenCalibrationNeverEnds) {
  FakeRadio::initializePins();
  ASSERT_EQ(radio_.reset(), Cc1200Error::None);
  ASSERT_EQ(radio_.configure(), Cc1200Error::None);
  fake_.setCalibrationStatusReads(UINT32_MAX);
  EXPECT_EQ(radio_.startRx(), Cc1200Error::StateTimeout);
}

TEST_F(Cc1200FakeTest, TransmitsEmptyOneByteAndLargestPackets) {
  bringUp();
  for (const std::size_t length : {std::size_t{0}, std::size_t{1}, std::size_t{126}}) {
    const std::vector<uint8_t> payload = pattern(length);
    sendAndComplete(payload);
    const auto sent = fake_.takeTransmitted();
    ASSERT_EQ(sent.size(), 1U) << length;
    EXPECT_EQ(sent[0], payload) << length;
    EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx) << length;  // TXOFF_MODE = RX
    EXPECT_EQ(fake_.txFifoSize(), 0U);
  }
  EXPECT_EQ(radio_.counters().packetsSent, 3);
}

TEST_F(Cc1200FakeTest, TransmitWhileSendingIsBusy) {
  bringUp();
  const std::vector<uint8_t> payload = pattern(4);
  ASSERT_EQ(radio_.transmit(payload.data(), 4), Cc1200Error::None);
  EXPECT_EQ(radio_.poll(), Cc1200Error::None);
  EXPECT_FALSE(radio_.takeTransmitDone());
  EXPECT_EQ(radio_.transmit(payload.data(), 4), Cc1200Error::Busy);
  ASSERT_TRUE(fake_.completeTransmission());
  EXPECT_EQ(radio_.poll(), Cc1200Error::None);
  EXPECT_TRUE(radio_.takeTransmitDone());
  EXPECT_FALSE(radio_.isTransmitting());
}

TEST_F(Cc1200FakeTest, LeftoverOfAnAbortedTransmissionIsFlushedFirst) {
  bringUp();
  const std::vector<uint8_t> first = pattern(30);
  ASSERT_EQ(radio_.transmit(first.data(), 30), Cc1200Error::None);
  ASSERT_EQ(radio_.idle(), Cc1200Error::None);  // aborts: the TX FIFO keeps the packet
  ASSERT_EQ(fake_.txFifoSize(), 31U);
  const std::vector<uint8_t> second = {0xC3, 0x3C};
  sendAndComplete(second);
  const auto sent = fake_.takeTransmitted();
  ASSERT_EQ(sent.size(), 1U);
  EXPECT_EQ(sent[0], second);
  EXPECT_EQ(fake_.strobeCount(cc::Strobe::SFTX), 3U);  // two in startRx(), one for the leftover
}

TEST_F(Cc1200FakeTest, OversizePacketNeverReachesTheFifo) {
  bringUp();
  const std::vector<uint8_t> payload = pattern(127);
  EXPECT_EQ(radio_.transmit(payload.data(), 127), Cc1200Error::PacketTooLong);
  EXPECT_EQ(fake_.txFifoSize(), 0U);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);
}

TEST_F(Cc1200FakeTest, ReceivesInjectedPacketWithAppendedStatus) {
  bringUp();
  const std::vector<uint8_t> payload = pattern(10);
  ASSERT_EQ(fake_.injectPacket(payload, -70, 20, true), host::InjectResult::Accepted);
  EXPECT_EQ(fake_.rxFifoSize(), 13U);  // length + 10 + RSSI + CRC_OK|LQI
  EXPECT_EQ(radio_.poll(), Cc1200Error::None);
  EXPECT_TRUE(radio_.isPacketLikely());
  drivers::Cc1200Packet packet = {};
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(std::vector<uint8_t>(packet.payload, packet.payload + packet.length), payload);
  EXPECT_EQ(packet.rssiDbm, -70);  // AGC_GAIN_ADJUST cancels the board offset
  EXPECT_EQ(packet.lqi, 20);
  EXPECT_TRUE(packet.crcOk);
  EXPECT_FALSE(radio_.isPacketLikely());
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::NoPacket);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);  // RXOFF_MODE = RX
  EXPECT_EQ(radio_.counters().packetsReceived, 1);
}

TEST_F(Cc1200FakeTest, ReceivesEmptyAndLargestPacketsInOrder) {
  bringUp();
  ASSERT_EQ(fake_.injectPacket({}, -90, 40, true), host::InjectResult::Accepted);
  drivers::Cc1200Packet packet = {};
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(packet.length, 0);
  EXPECT_EQ(packet.rssiDbm, -90);
  const std::vector<uint8_t> largest = pattern(cc::kMaxRxPayloadBytes);
  ASSERT_EQ(fake_.injectPacket(largest, -60, 3, true), host::InjectResult::Accepted);
  EXPECT_EQ(fake_.rxFifoSize(), 128U);
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(std::vector<uint8_t>(packet.payload, packet.payload + packet.length), largest);
  // Two short packets queue up in RX and come out oldest first.
  ASSERT_EQ(fake_.injectPacket({1, 2}, -50, 1, true), host::InjectResult::Accepted);
  ASSERT_EQ(fake_.injectPacket({3}, -55, 2, true), host::InjectResult::Accepted);
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(packet.length, 2);
  EXPECT_EQ(packet.payload[1], 2);
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(packet.length, 1);
  EXPECT_EQ(packet.payload[0], 3);
  EXPECT_EQ(packet.rssiDbm, -55);
}

TEST_F(Cc1200FakeTest, CrcFailedPacketIsReportedNotDropped) {
  bringUp();
  const std::vector<uint8_t> payload = pattern(8);
  ASSERT_EQ(fake_.injectPacket(payload, -85, 90, false), host::InjectResult::Accepted);
  drivers::Cc1200Packet packet = {};
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::CrcMismatch);
  EXPECT_FALSE(packet.crcOk);
  EXPECT_EQ(packet.length, 8);
  EXPECT_EQ(packet.lqi, 90);
  EXPECT_EQ(radio_.counters().crcErrors, 1);
  EXPECT_EQ(radio_.counters().packetsReceived, 0);
  EXPECT_EQ(fake_.rxFifoSize(), 0U);
}

TEST_F(Cc1200FakeTest, PacketLongerThanPktLenIsDiscardedByTheChip) {
  bringUp();
  EXPECT_EQ(fake_.injectPacket(pattern(126), -60, 5, true), host::InjectResult::TooLong);
  EXPECT_EQ(fake_.rxFifoSize(), 0U);
  drivers::Cc1200Packet packet = {};
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::NoPacket);
  uint8_t reason = 0;
  ASSERT_EQ(radio_.readRegister(cc::Register::MARC_STATUS1, reason), Cc1200Error::None);
  EXPECT_EQ(reason, static_cast<uint8_t>(cc::MarcStatus1::MaximumLengthExceeded));
}

// A length byte the packet engine should have refused (corrupt, or PKT_LEN misconfigured) that
// reaches the FIFO: 126 is one more than the FIFO holds with the status bytes; it must be
// refused at once (a lax check would wait for ever for a byte that cannot come), and the radio
// must receive the next packet. 125 is the largest that is read.
TEST_F(Cc1200FakeTest, LengthByteAboveTheFifoIsRefusedAndRxResumes) {
  bringUp();
  std::vector<uint8_t> raw = {static_cast<uint8_t>(cc::kMaxRxPayloadBytes + 1)};
  const std::vector<uint8_t> body = pattern(cc::kFifoBytes - 1U);
  raw.insert(raw.end(), body.begin(), body.end());
  ASSERT_EQ(fake_.injectRxBytes(raw), host::InjectResult::Accepted);
  EXPECT_EQ(fake_.rxFifoSize(), cc::kFifoBytes);
  drivers::Cc1200Packet packet = {};
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::BadLength);
  EXPECT_EQ(radio_.counters().badLengths, 1);
  EXPECT_EQ(fake_.rxFifoSize(), 0U);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);
  std::vector<uint8_t> largest = {cc::kMaxRxPayloadBytes};
  const std::vector<uint8_t> payload = pattern(cc::kMaxRxPayloadBytes);
  largest.insert(largest.end(), payload.begin(), payload.end());
  largest.push_back(0xC0);  // RSSI -64 dBm
  largest.push_back(0x85);  // CRC ok, LQI 5
  ASSERT_EQ(fake_.injectRxBytes(largest), host::InjectResult::Accepted);
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(std::vector<uint8_t>(packet.payload, packet.payload + packet.length), payload);
}

TEST_F(Cc1200FakeTest, RxFifoOverflowIsRecoveredAndRxResumes) {
  bringUp();
  ASSERT_EQ(fake_.injectPacket(pattern(60), -60, 5, true), host::InjectResult::Accepted);
  ASSERT_EQ(fake_.injectPacket(pattern(60), -60, 5, true), host::InjectResult::Accepted);
  ASSERT_EQ(fake_.injectPacket(pattern(60), -60, 5, true), host::InjectResult::Overflow);
  ASSERT_EQ(fake_.state(), host::FakeRadioState::RxFifoErr);
  EXPECT_EQ(radio_.poll(), Cc1200Error::RxFifoOverflow);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);
  EXPECT_EQ(fake_.rxFifoSize(), 0U);
  EXPECT_EQ(radio_.counters().rxOverflows, 1);
  ASSERT_EQ(fake_.injectPacket({9}, -60, 5, true), host::InjectResult::Accepted);
  drivers::Cc1200Packet packet = {};
  ASSERT_EQ(radio_.readPacket(packet), Cc1200Error::None);
  EXPECT_EQ(packet.payload[0], 9);
}

TEST_F(Cc1200FakeTest, RxFifoOverflowSeenByReadPacketIsRecovered) {
  bringUp();
  ASSERT_EQ(fake_.injectPacket(pattern(100), -60, 5, true), host::InjectResult::Accepted);
  ASSERT_EQ(fake_.injectPacket(pattern(100), -60, 5, true), host::InjectResult::Overflow);
  drivers::Cc1200Packet packet = {};
  EXPECT_EQ(radio_.readPacket(packet), Cc1200Error::RxFifoOverflow);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);
}

TEST_F(Cc1200FakeTest, TxFifoUnderflowIsRecoveredAndTxWorksAgain) {
  bringUp();
  fake_.armTxUnderflow();
  const std::vector<uint8_t> payload = pattern(20);
  ASSERT_EQ(radio_.transmit(payload.data(), 20), Cc1200Error::None);
  ASSERT_TRUE(fake_.completeTransmission());
  ASSERT_EQ(fake_.state(), host::FakeRadioState::TxFifoErr);
  EXPECT_EQ(radio_.poll(), Cc1200Error::TxFifoUnderflow);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);
  EXPECT_FALSE(radio_.isTransmitting());
  EXPECT_FALSE(radio_.takeTransmitDone());
  EXPECT_EQ(radio_.counters().txUnderflows, 1);
  EXPECT_TRUE(fake_.takeTransmitted().empty());
  sendAndComplete(payload);
  EXPECT_EQ(fake_.takeTransmitted().size(), 1U);
}

TEST_F(Cc1200FakeTest, RssiAndCarrierSenseInDbm) {
  bringUp();
  fake_.setInputPowerDbm(-81.5f);
  drivers::Cc1200Rssi rssi = {};
  ASSERT_EQ(radio_.readRssi(rssi), Cc1200Error::None);
  EXPECT_EQ(rssi.sixteenthsDbm, -1304);
  EXPECT_EQ(rssi.dbm, -82);
  EXPECT_TRUE(rssi.carrierSense);
  fake_.setInputPowerDbm(-100.0f);
  ASSERT_EQ(radio_.readRssi(rssi), Cc1200Error::None);
  EXPECT_EQ(rssi.dbm, -100);
  EXPECT_FALSE(rssi.carrierSense);
  ASSERT_EQ(radio_.idle(), Cc1200Error::None);
  EXPECT_EQ(radio_.readRssi(rssi), Cc1200Error::RssiNotValid);
}

TEST_F(Cc1200FakeTest, GpioInterruptMarksPacketsAndTransmissions) {
  bringUp();
  const uint32_t edgesBefore = fake_.gpio0Edges();
  ASSERT_EQ(fake_.injectPacket({1, 2, 3}, -60, 5, true), host::InjectResult::Accepted);
  EXPECT_EQ(fake_.gpio0Edges(), edgesBefore + 2);  // sync found, end of packet
  EXPECT_EQ(radio_.poll(), Cc1200Error::None);
  EXPECT_TRUE(radio_.isPacketLikely());
  EXPECT_FALSE(radio_.takeTransmitDone());
}

// ---------------------------------------------------------------------------------------------
// The fake on its own: bus-level behaviour the driver does not exercise.

class Cc1200FakeBusTest : public ::testing::Test {
 protected:
  Cc1200FakeBusTest() {
    // Let the power-on crystal start run out, as the driver's CHIP_RDYn wait would.
    fake_.setChipSelect(false);
    for (int i = 0; i < 10 && fake_.readSo(); ++i) {
    }
    fake_.setChipSelect(true);
  }
  std::vector<uint8_t> frame(std::initializer_list<uint8_t> mosi) {
    std::vector<uint8_t> miso;
    fake_.setChipSelect(false);
    for (const uint8_t byte : mosi) {
      miso.push_back(fake_.transfer(byte));
    }
    fake_.setChipSelect(true);
    return miso;
  }
  host::Cc1200Fake fake_;
};

TEST_F(Cc1200FakeBusTest, StatusByteOnEveryHeaderAndRegisterFiles) {
  EXPECT_EQ(frame({0x3D}), std::vector<uint8_t>({0x00}));
  frame({0x2F, 0x0C, 0x12});               // ext write FREQ2
  frame({0x6F, 0x0D, 0x34, 0x56});         // ext burst write FREQ1, FREQ0
  EXPECT_EQ(frame({0xEF, 0x0C, 0, 0, 0}),  // ext burst read
            std::vector<uint8_t>({0x00, 0x00, 0x12, 0x34, 0x56}));
  frame({0x43, 0x46, 0x93});  // normal burst write IOCFG0, SYNC3
  EXPECT_EQ(fake_.registerValue(cc::Register::IOCFG0), 0x46);
  EXPECT_EQ(frame({0x84, 0}), std::vector<uint8_t>({0x00, 0x93}));
  EXPECT_EQ(frame({0xAF, 0x8F, 0}), std::vector<uint8_t>({0x00, 0x00, 0x20}));  // PARTNUMBER
  EXPECT_EQ(frame({0xAF, 0x73, 0}), std::vector<uint8_t>({0x00, 0x00, 0x41}));  // MARCSTATE
  EXPECT_EQ(frame({0x34, 0x3D}), std::vector<uint8_t>({0x00, 0x10}));           // SRX, SNOP
}

TEST_F(Cc1200FakeBusTest, FlushesOnlyInIdleOrErrorAndIdleIgnoredInError) {
  frame({0x28, 0x20});  // PKT_CFG0: variable length
  frame({0x29, 0x3F});  // RFEND_CFG1: stay in RX after a packet
  frame({0x3F, 0x01});  // one byte into the TX FIFO
  frame({0x34});        // SRX
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Rx);
  ASSERT_EQ(fake_.injectPacket({1, 2}, -50, 1, true), host::InjectResult::Accepted);
  frame({0x3A});  // SFRX in RX: ignored
  EXPECT_EQ(fake_.rxFifoSize(), 5U);
  EXPECT_EQ(frame({0xBF, 0, 0xBF, 0}), std::vector<uint8_t>({0x10, 0x02, 0x10, 0x01}));
  frame({0xFF, 0, 0, 0, 0});  // reads past the end: RX FIFO underflow
  EXPECT_EQ(fake_.state(), host::FakeRadioState::RxFifoErr);
  EXPECT_EQ(frame({0x36, 0x3D}), std::vector<uint8_t>({0x60, 0x60}));  // SIDLE ignored
  frame({0x3A});                                                       // SFRX leaves the error
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Idle);
  EXPECT_EQ(fake_.txFifoSize(), 1U);
  frame({0x3B});  // SFTX in IDLE
  EXPECT_EQ(fake_.txFifoSize(), 0U);
  frame({0x35});  // STX with an empty TX FIFO: underflow
  EXPECT_EQ(fake_.state(), host::FakeRadioState::TxFifoErr);
}

TEST_F(Cc1200FakeBusTest, TxFifoHoldsAtMost128Bytes) {
  std::vector<uint8_t> mosi = {0x7F};
  mosi.insert(mosi.end(), 128, 0xAA);
  fake_.setChipSelect(false);
  for (const uint8_t byte : mosi) {
    fake_.transfer(byte);
  }
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Idle);
  fake_.transfer(0xAA);  // byte 129
  fake_.setChipSelect(true);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::TxFifoErr);
  EXPECT_EQ(fake_.txFifoSize(), 128U);
}

TEST_F(Cc1200FakeBusTest, Gpio0FollowsIocfg0) {
  bool level = false;
  int edges = 0;
  fake_.setGpio0Listener([&](bool newLevel) {
    level = newLevel;
    ++edges;
  });
  frame({0x03, 0x46});  // inverted PKT_SYNC_RXTX: idles high
  EXPECT_TRUE(level);
  frame({0x03, 0x33});  // HW0
  EXPECT_FALSE(fake_.gpio0());
  frame({0x03, 0x73});  // inverted HW0
  EXPECT_TRUE(fake_.gpio0());
  frame({0x03, 0x1A, 0x35});  // RX0TX1_CFG, then STX with an empty FIFO
  EXPECT_FALSE(fake_.gpio0());
  EXPECT_EQ(edges, 4);
}

TEST_F(Cc1200FakeBusTest, BytesWithoutChipSelectAreIgnored) {
  EXPECT_EQ(fake_.transfer(0x34), 0xFF);
  EXPECT_EQ(fake_.state(), host::FakeRadioState::Idle);
  EXPECT_EQ(fake_.ignoredBytes(), 1U);
}

}  // namespace
