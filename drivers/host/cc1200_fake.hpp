// drivers/host/cc1200_fake.hpp — register-level fake CC1200 on a host SPI bus, for tests and world.
// SPDX-License-Identifier: Apache-2.0
//
// Behaves like the chip on its pins: CSn, SO (CHIP_RDYn), the SPI byte stream (header parsing,
// normal and extended register files, bursts, FIFO access, strobes, a status byte on every
// byte), a small MARC state machine, the two 128-byte FIFOs with their error states and GPIO0
// as configured by IOCFG0. The world (or a test) injects received packets and takes the
// transmitted ones. FakeCc1200Spi/Cs/Miso<Slot> are static bus and pin types that route to the
// fake attached to `Slot`, so the real driver template runs unchanged against it.
#pragma once

#include <stdint.h>

#include <array>
#include <deque>
#include <functional>
#include <map>
#include <vector>

#include "drivers/cc1200/cc1200_regs.hpp"

namespace host {

/// Result of Cc1200Fake::injectPacket().
enum class InjectResult : uint8_t {
  Accepted,    ///< in the RX FIFO, GPIO0 pulsed
  NotInRx,     ///< the radio was not listening: the packet is lost in the air
  TooLong,     ///< longer than PKT_LEN: discarded by the packet engine (MARC_STATUS1 0x04)
  CrcFlushed,  ///< bad CRC with FIFO_CFG.CRC_AUTOFLUSH: discarded (MARC_STATUS1 0x06)
  Overflow,    ///< did not fit the RX FIFO: RX_FIFO_ERR (MARC_STATUS1 0x09)
};

/// The fake's main radio state (what MARCSTATE and the status byte report).
enum class FakeRadioState : uint8_t { Idle, Rx, Tx, FastTxOn, RxFifoErr, TxFifoErr };

class Cc1200Fake {
 public:
  /// Powered on: registers at their reset values, IDLE, crystal running.
  Cc1200Fake();

  // --- the SPI side (called through the bus and pin types) ---

  /// CSn level: false = selected. Deselecting ends the current frame.
  void setChipSelect(bool isHigh);
  bool chipSelectHigh() const { return csnHigh_; }
  /// One SPI byte: returns what the chip shifts out on SO while `mosi` goes in.
  uint8_t transfer(uint8_t mosi);
  /// SO level between bytes: CHIP_RDYn while CSn is low (each read while the crystal is still
  /// starting counts towards it being ready); GPIO1 (high, HIGHZ pulled up) while CSn is high.
  bool readSo();

  // --- the world side ---

  /// A packet arrives over the air with this RSSI at the antenna (dBm), LQI and CRC result.
  /// In variable-length mode the length byte is added; with APPEND_STATUS the two status bytes.
  InjectResult injectPacket(const std::vector<uint8_t>& payload, int8_t rssiDbm, uint8_t lqi,
                            bool crcOk);
  /// Raw bytes into the RX FIFO as the packet engine would hand them over (length byte and
  /// appended status included, nothing checked): a corrupt length byte, a misconfigured
  /// PKT_LEN, or fuzz input for the driver's RX path. NotInRx unless listening; Overflow (and
  /// RX_FIFO_ERR) when the FIFO fills.
  InjectResult injectRxBytes(const std::vector<uint8_t>& bytes);
  /// Ends the packet on air after STX: takes it from the TX FIFO into transmitted(), GPIO0
  /// falls, the radio goes to TXOFF_MODE. If the FIFO holds less than the packet (or an
  /// underflow was armed) it enters TX_FIFO_ERR instead. False if not in TX.
  bool completeTransmission();
  /// Packets sent so far (payload only), oldest first; the call empties the list.
  std::vector<std::vector<uint8_t>> takeTransmitted();
  /// Input power at the antenna that RSSI1/RSSI0 report while in RX (dBm, 1/16 dB resolution).
  void setInputPowerDbm(float dbm);
  /// Board offset between the antenna level and the raw RSSI (the chip reports raw plus
  /// AGC_GAIN_ADJUST). Default -81 dB, what kRssiOffsetDb compensates.
  void setBoardRssiOffsetDb(int8_t offsetDb) { boardOffsetDb_ = offsetDb; }
  /// SO reads with CSn low that report CHIP_RDYn = 1 after power-on or SRES (crystal start).
  /// UINT32_MAX: the chip never becomes ready.
  void setCrystalStartReads(uint32_t reads) { crystalStartReads_ = reads; }
  /// Status bytes that report CALIBRATE then SETTLING after SRX/STX from IDLE with FS_AUTOCAL.
  void setCalibrationStatusReads(uint32_t reads) { calibrationReads_ = reads; }
  /// The next completeTransmission() ends in TX_FIFO_ERR (underflow) instead of sending.
  void armTxUnderflow() { txUnderflowArmed_ = true; }
  /// Called with the new GPIO0 level on every change (the board's INT2 line).
  void setGpio0Listener(std::function<void(bool)> listener) { gpio0Listener_ = listener; }

  // --- inspection ---

  /// Register file content (normal or extended address as in drivers::cc1200::Register).
  uint8_t registerValue(drivers::cc1200::Register reg) const;
  FakeRadioState state() const { return state_; }
  bool gpio0() const;
  std::size_t rxFifoSize() const { return rxFifo_.size(); }
  std::size_t txFifoSize() const { return txFifo_.size(); }
  /// How often each strobe was accepted or ignored (by strobe byte).
  uint32_t strobeCount(drivers::cc1200::Strobe strobe) const;
  /// Bytes clocked while CSn was high or while the chip was not ready (bus misuse).
  uint32_t ignoredBytes() const { return ignoredBytes_; }
  uint32_t gpio0Edges() const { return gpio0Edges_; }

 private:
  enum class Phase : uint8_t { Header, ExtendedAddress, DirectAddress, Data };

  void powerOnReset();
  uint8_t status() const;
  drivers::cc1200::ChipState reportedState() const;
  void consumeTransitional();
  void headerByte(uint8_t header);
  uint8_t dataByte(uint8_t mosi);
  void applyStrobe(uint8_t strobe);
  void enterRxOrTx(FakeRadioState target);
  InjectResult deliverRxBytes(const std::vector<uint8_t>& bytes);
  void startTx();
  void enterTxFifoError(drivers::cc1200::MarcStatus1 reason);
  void enterRxFifoError(drivers::cc1200::MarcStatus1 reason);
  uint8_t readRegisterByte(uint16_t address);
  void writeRegisterByte(uint16_t address, uint8_t value);
  uint8_t& cell(uint16_t address);
  uint8_t cellValue(uint16_t address) const;
  uint8_t marcStateValue() const;
  bool signalLevel(uint8_t iocfg) const;
  void goTo(FakeRadioState target);
  int16_t reportedRssiSixteenths(float inputDbm) const;
  FakeRadioState offModeState(uint8_t mode) const;
  bool isVariableLength() const;
  void setSync(bool active);
  void updateGpio();

  std::array<uint8_t, 0x2F> normal_{};
  std::array<uint8_t, 256> extended_{};
  std::deque<uint8_t> rxFifo_;
  std::deque<uint8_t> txFifo_;
  std::vector<std::vector<uint8_t>> transmitted_;
  std::map<uint8_t, uint32_t> strobeCounts_;
  std::function<void(bool)> gpio0Listener_;

  FakeRadioState state_ = FakeRadioState::Idle;
  bool csnHigh_ = true;
  Phase phase_ = Phase::Header;
  bool isRead_ = false;
  bool isBurst_ = false;
  bool isFifo_ = false;
  bool isDirectFifo_ = false;
  uint16_t address_ = 0;
  uint32_t notReadyReads_ = 0;
  uint32_t crystalStartReads_ = 2;
  uint32_t calibrationReads_ = 0;
  uint32_t transitionalLeft_ = 0;
  bool txUnderflowArmed_ = false;
  bool powerDownPending_ = false;
  bool asleep_ = false;
  bool syncActive_ = false;
  bool lastGpio0_ = false;
  uint32_t gpio0Edges_ = 0;
  uint32_t ignoredBytes_ = 0;
  float inputPowerDbm_ = -110.0f;
  int8_t boardOffsetDb_ = -81;
  uint8_t marcStatus1_ = 0;
  uint8_t lastPacketRssi_ = 0;
  uint8_t lastPacketLqi_ = 0;
};

/// Static SPI bus type (drivers/bus/spi.hpp) bound to the fake attached to `Slot`.
template <uint8_t Slot>
struct FakeCc1200Spi {
  static Cc1200Fake* fake;
  static void initialize() {}
  static uint8_t transfer(uint8_t byte) { return fake->transfer(byte); }
  static bool takeTimeout() { return false; }
};
template <uint8_t Slot>
Cc1200Fake* FakeCc1200Spi<Slot>::fake = nullptr;

/// CSn pin of the fake attached to `Slot`.
template <uint8_t Slot>
struct FakeCc1200Cs {
  static void setOutput() {}
  static void setInput() {}
  static void set() { FakeCc1200Spi<Slot>::fake->setChipSelect(true); }
  static void reset() { FakeCc1200Spi<Slot>::fake->setChipSelect(false); }
  static void toggle() { FakeCc1200Spi<Slot>::fake->setChipSelect(!read()); }
  static bool read() { return FakeCc1200Spi<Slot>::fake->chipSelectHigh(); }
};

/// MISO (SO) pin of the fake attached to `Slot`.
template <uint8_t Slot>
struct FakeCc1200Miso {
  static void setOutput() {}
  static void setInput() {}
  static void set() {}
  static void reset() {}
  static void toggle() {}
  static bool read() { return FakeCc1200Spi<Slot>::fake->readSo(); }
};

/// Attaches `fake` to `Slot` (nullptr detaches). The fake must outlive its use by the driver.
template <uint8_t Slot>
void attachCc1200Fake(Cc1200Fake* fake) {
  FakeCc1200Spi<Slot>::fake = fake;
}

}  // namespace host
