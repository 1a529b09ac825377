// drivers/host/cc1200_fake.cpp — the register-level fake CC1200.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/host/cc1200_fake.hpp"

#include <cmath>

namespace host {

namespace cc = drivers::cc1200;

namespace {

constexpr uint16_t kExtended = cc::kExtendedFlag;
constexpr uint16_t at(cc::Register reg) { return static_cast<uint16_t>(reg); }
constexpr uint8_t ext(cc::Register reg) { return cc::addressOf(reg); }

// PARTVERSION is not given in hardware.md: the fake reports this value.
constexpr uint8_t kFakePartVersion = 0x11;
// MARCSTATE bits 6:5 (MARC_2PIN_STATE): an idle chip reads 0x41 (hardware.md 1.7); the fake
// reports the same two bits in every state.
constexpr uint8_t kMarc2PinBits = 0x40;

}  // namespace

Cc1200Fake::Cc1200Fake() { powerOnReset(); }

void Cc1200Fake::powerOnReset() {
  normal_.fill(0);
  extended_.fill(0);
  // Reset values from hardware.md 1.10, 1.11 and 1.15; the others read 0 in the fake (the
  // driver writes every register it relies on).
  cell(at(cc::Register::IOCFG3)) = 0x06;
  cell(at(cc::Register::IOCFG2)) = 0x07;
  cell(at(cc::Register::IOCFG1)) = 0x30;
  cell(at(cc::Register::IOCFG0)) = 0x3C;
  cell(at(cc::Register::SYNC3)) = 0x93;
  cell(at(cc::Register::SYNC2)) = 0x0B;
  cell(at(cc::Register::SYNC1)) = 0x51;
  cell(at(cc::Register::SYNC0)) = 0xDE;
  cell(at(cc::Register::FIFO_CFG)) = 0x80;
  cell(at(cc::Register::SETTLING_CFG)) = 0x0B;
  cell(at(cc::Register::FS_CFG)) = 0x02;
  cell(at(cc::Register::PKT_CFG2)) = 0x04;
  cell(at(cc::Register::PKT_CFG1)) = 0x03;
  cell(at(cc::Register::PKT_CFG0)) = 0x00;
  cell(at(cc::Register::RFEND_CFG1)) = 0x0F;
  cell(at(cc::Register::RFEND_CFG0)) = 0x00;
  cell(at(cc::Register::PA_CFG1)) = 0x7F;
  cell(at(cc::Register::PKT_LEN)) = 0x03;
  cell(at(cc::Register::PARTNUMBER)) = cc::kPartNumberCc1200;
  cell(at(cc::Register::PARTVERSION)) = kFakePartVersion;
  rxFifo_.clear();
  txFifo_.clear();
  state_ = FakeRadioState::Idle;
  phase_ = Phase::Header;
  transitionalLeft_ = 0;
  marcStatus1_ = 0;
  powerDownPending_ = false;
  asleep_ = false;
  syncActive_ = false;
  notReadyReads_ = crystalStartReads_;
  updateGpio();
}

uint8_t& Cc1200Fake::cell(uint16_t address) {
  if ((address & 0xFF00U) == kExtended) {
    return extended_[address & 0xFFU];
  }
  return normal_[address % normal_.size()];
}

uint8_t Cc1200Fake::cellValue(uint16_t address) const {
  if ((address & 0xFF00U) == kExtended) {
    return extended_[address & 0xFFU];
  }
  return normal_[address % normal_.size()];
}

uint8_t Cc1200Fake::registerValue(cc::Register reg) const { return cellValue(at(reg)); }

uint32_t Cc1200Fake::strobeCount(cc::Strobe strobe) const {
  const auto found = strobeCounts_.find(static_cast<uint8_t>(strobe));
  return found == strobeCounts_.end() ? 0 : found->second;
}

// --- SPI side ---

void Cc1200Fake::setChipSelect(bool isHigh) {
  if (isHigh == csnHigh_) {
    return;
  }
  csnHigh_ = isHigh;
  phase_ = Phase::Header;
  if (isHigh && powerDownPending_) {
    // SPWD / SXOFF take effect when CSn goes high; configuration is retained.
    powerDownPending_ = false;
    asleep_ = true;
  } else if (!isHigh && asleep_) {
    // CSn low wakes the chip; the crystal restarts.
    asleep_ = false;
    state_ = FakeRadioState::Idle;
    notReadyReads_ = crystalStartReads_;
  }
  updateGpio();
}

bool Cc1200Fake::readSo() {
  if (csnHigh_) {
    return signalLevel(cellValue(at(cc::Register::IOCFG1)));
  }
  if (notReadyReads_ > 0) {
    if (notReadyReads_ != UINT32_MAX) {
      --notReadyReads_;
    }
    return true;
  }
  return false;
}

cc::ChipState Cc1200Fake::reportedState() const {
  if (transitionalLeft_ > 0) {
    return transitionalLeft_ > calibrationReads_ / 2 ? cc::ChipState::Calibrate
                                                     : cc::ChipState::Settling;
  }
  switch (state_) {
    case FakeRadioState::Idle:
      return cc::ChipState::Idle;
    case FakeRadioState::Rx:
      return cc::ChipState::Rx;
    case FakeRadioState::Tx:
      return cc::ChipState::Tx;
    case FakeRadioState::FastTxOn:
      return cc::ChipState::FastTxReady;
    case FakeRadioState::RxFifoErr:
      return cc::ChipState::RxFifoError;
    case FakeRadioState::TxFifoErr:
      return cc::ChipState::TxFifoError;
  }
  return cc::ChipState::Idle;
}

uint8_t Cc1200Fake::status() const {
  return cc::statusByte(notReadyReads_ == 0 && !asleep_, reportedState());
}

void Cc1200Fake::consumeTransitional() {
  if (transitionalLeft_ > 0 && transitionalLeft_ != UINT32_MAX) {
    --transitionalLeft_;
    if (transitionalLeft_ == 0) {
      updateGpio();
    }
  }
}

uint8_t Cc1200Fake::transfer(uint8_t mosi) {
  if (csnHigh_ || asleep_ || notReadyReads_ > 0) {
    // Not selected, or SO still shows CHIP_RDYn = 1: the chip does not listen.
    ++ignoredBytes_;
    return csnHigh_ ? 0xFF : status();
  }
  switch (phase_) {
    case Phase::Header: {
      const uint8_t out = status();
      consumeTransitional();
      headerByte(mosi);
      return out;
    }
    case Phase::ExtendedAddress:
      address_ = static_cast<uint16_t>(kExtended | mosi);
      phase_ = Phase::Data;
      return status();
    case Phase::DirectAddress:
      address_ = mosi;
      phase_ = Phase::Data;
      return status();
    case Phase::Data:
      return dataByte(mosi);
  }
  return 0xFF;
}

void Cc1200Fake::headerByte(uint8_t header) {
  isRead_ = (header & cc::kHeaderRead) != 0;
  isBurst_ = (header & cc::kHeaderBurst) != 0;
  isFifo_ = false;
  isDirectFifo_ = false;
  const uint8_t address = header & cc::kHeaderAddressMask;
  if (address >= cc::kFirstStrobe && address <= cc::kLastStrobe) {
    applyStrobe(address);
    phase_ = Phase::Header;  // strobes carry no data; the next byte is a new header
  } else if (address == cc::kExtendedAddress) {
    phase_ = Phase::ExtendedAddress;
  } else if (address == cc::kDirectFifoAddress) {
    isDirectFifo_ = true;
    phase_ = Phase::DirectAddress;
  } else if (address == cc::kFifoAddress) {
    isFifo_ = true;
    phase_ = Phase::Data;
  } else {
    address_ = address;
    phase_ = Phase::Data;
  }
}

uint8_t Cc1200Fake::dataByte(uint8_t mosi) {
  uint8_t out = status();
  if (isFifo_) {
    if (isRead_) {
      if (rxFifo_.empty()) {
        enterRxFifoError(cc::MarcStatus1::RxFifoUnderflow);
        out = 0;
      } else {
        out = rxFifo_.front();
        rxFifo_.pop_front();
        updateGpio();
      }
    } else if (txFifo_.size() >= cc::kFifoBytes) {
      enterTxFifoError(cc::MarcStatus1::TxFifoOverflow);
    } else {
      txFifo_.push_back(mosi);
      updateGpio();
    }
  } else if (isDirectFifo_) {
    // FIFO RAM relative to the first unread (RX, bit 7 set) or unsent (TX) byte; positions past
    // the current content read 0 and ignore writes.
    std::deque<uint8_t>& fifo = (address_ & 0x80U) != 0 ? rxFifo_ : txFifo_;
    const std::size_t index = address_ & 0x7FU;
    if (isRead_) {
      out = index < fifo.size() ? fifo[index] : 0;
    } else if (index < fifo.size()) {
      fifo[index] = mosi;
    }
    address_ = static_cast<uint16_t>((address_ & 0x80U) | ((address_ + 1U) & 0x7FU));
  } else {
    if (isRead_) {
      out = readRegisterByte(address_);
    } else {
      writeRegisterByte(address_, mosi);
    }
    if ((address_ & 0xFF00U) == kExtended) {
      address_ = static_cast<uint16_t>(kExtended | ((address_ + 1U) & 0xFFU));
    } else {
      address_ = static_cast<uint16_t>((address_ + 1U) % normal_.size());
    }
  }
  if (!isBurst_) {
    phase_ = Phase::Header;
  }
  return out;
}

int16_t Cc1200Fake::reportedRssiSixteenths(float inputDbm) const {
  // The chip measures raw = input - board offset and reports raw + AGC_GAIN_ADJUST.
  const int8_t adjust = static_cast<int8_t>(cellValue(at(cc::Register::AGC_GAIN_ADJUST)));
  const float reported = inputDbm - static_cast<float>(boardOffsetDb_) + static_cast<float>(adjust);
  long sixteenths = std::lround(reported * 16.0f);
  if (sixteenths > 2047) {
    sixteenths = 2047;
  }
  if (sixteenths < -2048) {
    sixteenths = -2048;
  }
  return static_cast<int16_t>(sixteenths);
}

uint8_t Cc1200Fake::marcStateValue() const {
  cc::MarcState marc = cc::MarcState::Idle;
  if (transitionalLeft_ > 0) {
    marc = cc::MarcState::StartCal;
  } else {
    switch (state_) {
      case FakeRadioState::Idle:
        marc = cc::MarcState::Idle;
        break;
      case FakeRadioState::Rx:
        marc = cc::MarcState::Rx;
        break;
      case FakeRadioState::Tx:
        marc = cc::MarcState::Tx;
        break;
      case FakeRadioState::FastTxOn:
        marc = cc::MarcState::FsTxOn;
        break;
      case FakeRadioState::RxFifoErr:
        marc = cc::MarcState::RxFifoErr;
        break;
      case FakeRadioState::TxFifoErr:
        marc = cc::MarcState::TxFifoErr;
        break;
    }
  }
  return static_cast<uint8_t>(kMarc2PinBits | static_cast<uint8_t>(marc));
}

uint8_t Cc1200Fake::readRegisterByte(uint16_t address) {
  if ((address & 0xFF00U) != kExtended) {
    return cellValue(address);
  }
  const uint8_t e = static_cast<uint8_t>(address & 0xFFU);
  const bool isListening = state_ == FakeRadioState::Rx && transitionalLeft_ == 0;
  if (e == ext(cc::Register::MARCSTATE)) {
    return marcStateValue();
  }
  if (e == ext(cc::Register::NUM_TXBYTES)) {
    return static_cast<uint8_t>(txFifo_.size());
  }
  if (e == ext(cc::Register::NUM_RXBYTES)) {
    return static_cast<uint8_t>(rxFifo_.size());
  }
  if (e == ext(cc::Register::FIFO_NUM_TXBYTES)) {
    return static_cast<uint8_t>(cc::kFifoBytes - txFifo_.size());
  }
  if (e == ext(cc::Register::FIFO_NUM_RXBYTES)) {
    return static_cast<uint8_t>(rxFifo_.size());
  }
  if (e == ext(cc::Register::RSSI1) || e == ext(cc::Register::RSSI0)) {
    if (!isListening) {
      return e == ext(cc::Register::RSSI1) ? 0x80 : 0x00;
    }
    const int16_t sixteenths = reportedRssiSixteenths(inputPowerDbm_);
    const uint16_t raw = static_cast<uint16_t>(sixteenths) & 0x0FFFU;
    if (e == ext(cc::Register::RSSI1)) {
      return static_cast<uint8_t>(raw >> 4);
    }
    const int8_t threshold = static_cast<int8_t>(cellValue(at(cc::Register::AGC_CS_THR)));
    const bool carrier = sixteenths > static_cast<int16_t>(threshold) * 16;
    return static_cast<uint8_t>(((raw & 0x0FU) << 3) | (carrier ? cc::kRssi0CarrierSense : 0) |
                                cc::kRssi0CarrierSenseValid | cc::kRssi0Valid);
  }
  if (e == ext(cc::Register::LQI_VAL)) {
    return lastPacketLqi_;
  }
  if (e == ext(cc::Register::MARC_STATUS1)) {
    const uint8_t value = marcStatus1_;  // cleared when read
    marcStatus1_ = 0;
    return value;
  }
  if (e == ext(cc::Register::MODEM_STATUS1)) {
    return static_cast<uint8_t>((rxFifo_.size() >= cc::kFifoBytes ? 0x40 : 0) |
                                (rxFifo_.empty() ? 0x10 : 0) |
                                (state_ == FakeRadioState::RxFifoErr ? 0x08 : 0));
  }
  if (e == ext(cc::Register::MODEM_STATUS0)) {
    return static_cast<uint8_t>((txFifo_.size() >= cc::kFifoBytes ? 0x08 : 0) |
                                (state_ == FakeRadioState::TxFifoErr ? 0x01 : 0));
  }
  return extended_[e];
}

void Cc1200Fake::writeRegisterByte(uint16_t address, uint8_t value) {
  if ((address & 0xFF00U) == kExtended) {
    const uint8_t e = static_cast<uint8_t>(address & 0xFFU);
    // Configuration (0x00-0x39) and the AES area (0xE0-0xFF) are writable; status registers
    // and FIFO pointers are read-only in the fake.
    if (e > ext(cc::Register::PA_CFG3) && e < 0xE0) {
      return;
    }
  }
  cell(address) = value;
  updateGpio();
}

// --- MARC state machine ---

void Cc1200Fake::enterRxOrTx(FakeRadioState target) {
  const uint8_t autocal = (cellValue(at(cc::Register::SETTLING_CFG)) >> 3) & 0x03U;
  if (state_ == FakeRadioState::Idle && (autocal == 1 || autocal == 3)) {
    transitionalLeft_ = calibrationReads_;
  }
  if (target == FakeRadioState::Tx) {
    startTx();
  } else {
    syncActive_ = false;
    state_ = target;
    updateGpio();
  }
}

void Cc1200Fake::startTx() {
  if (txFifo_.empty()) {
    enterTxFifoError(cc::MarcStatus1::TxFifoUnderflow);
    return;
  }
  state_ = FakeRadioState::Tx;
  setSync(true);  // preamble and sync word go out
}

void Cc1200Fake::enterTxFifoError(cc::MarcStatus1 reason) {
  state_ = FakeRadioState::TxFifoErr;
  marcStatus1_ = static_cast<uint8_t>(reason);
  transitionalLeft_ = 0;
  setSync(false);
}

void Cc1200Fake::enterRxFifoError(cc::MarcStatus1 reason) {
  state_ = FakeRadioState::RxFifoErr;
  marcStatus1_ = static_cast<uint8_t>(reason);
  transitionalLeft_ = 0;
  setSync(false);
}

FakeRadioState Cc1200Fake::offModeState(uint8_t mode) const {
  switch (mode & 0x03U) {
    case 0:
      return FakeRadioState::Idle;
    case 1:
      return FakeRadioState::FastTxOn;
    case 2:
      return FakeRadioState::Tx;
    default:
      return FakeRadioState::Rx;
  }
}

void Cc1200Fake::goTo(FakeRadioState target) {
  if (target == FakeRadioState::Tx) {
    startTx();
  } else {
    state_ = target;
    updateGpio();
  }
}

void Cc1200Fake::applyStrobe(uint8_t strobe) {
  ++strobeCounts_[strobe];
  const bool isError = state_ == FakeRadioState::RxFifoErr || state_ == FakeRadioState::TxFifoErr;
  switch (static_cast<cc::Strobe>(strobe)) {
    case cc::Strobe::SRES:
      powerOnReset();
      break;
    case cc::Strobe::SFSTXON:
      if (state_ == FakeRadioState::Idle || state_ == FakeRadioState::Rx) {
        state_ = FakeRadioState::FastTxOn;
        updateGpio();
      }
      break;
    case cc::Strobe::SXOFF:
    case cc::Strobe::SPWD:
      if (state_ == FakeRadioState::Idle) {
        powerDownPending_ = true;
      }
      break;
    case cc::Strobe::SCAL:
      if (state_ == FakeRadioState::Idle) {
        transitionalLeft_ = calibrationReads_;
      }
      break;
    case cc::Strobe::SRX:
      if (!isError && transitionalLeft_ == 0) {
        enterRxOrTx(FakeRadioState::Rx);
      }
      break;
    case cc::Strobe::STX:
      if (!isError && state_ != FakeRadioState::Tx && transitionalLeft_ == 0) {
        enterRxOrTx(FakeRadioState::Tx);
      }
      break;
    case cc::Strobe::SIDLE:
      // Ignored in the FIFO error states, which only a flush leaves.
      if (!isError) {
        transitionalLeft_ = 0;
        state_ = FakeRadioState::Idle;
        setSync(false);
      }
      break;
    case cc::Strobe::SFRX:
      if (state_ == FakeRadioState::Idle || state_ == FakeRadioState::RxFifoErr) {
        rxFifo_.clear();
        state_ = FakeRadioState::Idle;
        updateGpio();
      }
      break;
    case cc::Strobe::SFTX:
      if (state_ == FakeRadioState::Idle || state_ == FakeRadioState::TxFifoErr) {
        txFifo_.clear();
        state_ = FakeRadioState::Idle;
        updateGpio();
      }
      break;
    case cc::Strobe::SAFC:
    case cc::Strobe::SWOR:
    case cc::Strobe::SWORRST:
    case cc::Strobe::SNOP:
      // Frequency-offset correction and eWOR are not modelled: counted only.
      break;
  }
}

bool Cc1200Fake::isVariableLength() const {
  return ((cellValue(at(cc::Register::PKT_CFG0)) >> 5) & 0x03U) == 1;
}

// --- world side ---

InjectResult Cc1200Fake::injectPacket(const std::vector<uint8_t>& payload, int8_t rssiDbm,
                                      uint8_t lqi, bool crcOk) {
  if (state_ != FakeRadioState::Rx || transitionalLeft_ > 0) {
    return InjectResult::NotInRx;
  }
  const int16_t rssiSixteenths = reportedRssiSixteenths(static_cast<float>(rssiDbm));
  const long rssiReported = std::lround(static_cast<float>(rssiSixteenths) / 16.0f);
  lastPacketRssi_ = static_cast<uint8_t>(static_cast<int8_t>(rssiReported));
  lastPacketLqi_ = static_cast<uint8_t>((crcOk ? cc::kAppendedCrcOk : 0) | (lqi & 0x7FU));
  setSync(true);  // sync word found
  const bool isVariable = isVariableLength();
  const uint8_t maximum = cellValue(at(cc::Register::PKT_LEN));
  if (isVariable && payload.size() > maximum) {
    marcStatus1_ = static_cast<uint8_t>(cc::MarcStatus1::MaximumLengthExceeded);
    setSync(false);
    return InjectResult::TooLong;
  }
  const uint8_t pktCfg1 = cellValue(at(cc::Register::PKT_CFG1));
  const bool hasCrc = ((pktCfg1 >> 1) & 0x03U) != 0;
  const bool autoflush = (cellValue(at(cc::Register::FIFO_CFG)) & 0x80U) != 0;
  if (hasCrc && !crcOk && autoflush) {
    marcStatus1_ = static_cast<uint8_t>(cc::MarcStatus1::CrcError);
    setSync(false);
    return InjectResult::CrcFlushed;
  }
  // Length byte, payload, status bytes: sized once (GCC 12 misreads push_back then insert).
  std::vector<uint8_t> bytes(isVariable ? 1U : 0U);
  if (isVariable) {
    bytes[0] = static_cast<uint8_t>(payload.size());
  }
  bytes.resize(bytes.size() + payload.size());
  std::copy(payload.begin(), payload.end(),
            bytes.end() - static_cast<std::ptrdiff_t>(payload.size()));
  if ((pktCfg1 & 0x01U) != 0) {
    bytes.push_back(lastPacketRssi_);
    bytes.push_back(lastPacketLqi_);
  }
  return deliverRxBytes(bytes);
}

InjectResult Cc1200Fake::injectRxBytes(const std::vector<uint8_t>& bytes) {
  if (state_ != FakeRadioState::Rx || transitionalLeft_ > 0) {
    return InjectResult::NotInRx;
  }
  setSync(true);
  return deliverRxBytes(bytes);
}

InjectResult Cc1200Fake::deliverRxBytes(const std::vector<uint8_t>& bytes) {
  for (const uint8_t byte : bytes) {
    if (rxFifo_.size() >= cc::kFifoBytes) {
      enterRxFifoError(cc::MarcStatus1::RxFifoOverflow);
      return InjectResult::Overflow;
    }
    rxFifo_.push_back(byte);
  }
  marcStatus1_ = static_cast<uint8_t>(cc::MarcStatus1::RxFinished);
  const uint8_t rxoffMode = (cellValue(at(cc::Register::RFEND_CFG1)) >> 4) & 0x03U;
  syncActive_ = false;
  goTo(offModeState(rxoffMode));
  updateGpio();
  return InjectResult::Accepted;
}

bool Cc1200Fake::completeTransmission() {
  if (state_ != FakeRadioState::Tx || transitionalLeft_ > 0) {
    return false;
  }
  std::size_t length = cellValue(at(cc::Register::PKT_LEN));
  std::size_t skip = 0;
  if (isVariableLength()) {
    length = txFifo_.empty() ? 0 : txFifo_.front();
    skip = 1;
  }
  if (txUnderflowArmed_ || txFifo_.empty() || txFifo_.size() < skip + length) {
    txUnderflowArmed_ = false;
    txFifo_.clear();
    enterTxFifoError(cc::MarcStatus1::TxFifoUnderflow);
    return true;
  }
  txFifo_.erase(txFifo_.begin(), txFifo_.begin() + static_cast<std::ptrdiff_t>(skip));
  std::vector<uint8_t> packet(txFifo_.begin(),
                              txFifo_.begin() + static_cast<std::ptrdiff_t>(length));
  txFifo_.erase(txFifo_.begin(), txFifo_.begin() + static_cast<std::ptrdiff_t>(length));
  transmitted_.push_back(packet);
  marcStatus1_ = static_cast<uint8_t>(cc::MarcStatus1::TxFinished);
  const uint8_t txoffMode = (cellValue(at(cc::Register::RFEND_CFG0)) >> 4) & 0x03U;
  syncActive_ = false;
  goTo(offModeState(txoffMode));
  updateGpio();
  return true;
}

std::vector<std::vector<uint8_t>> Cc1200Fake::takeTransmitted() {
  std::vector<std::vector<uint8_t>> packets;
  packets.swap(transmitted_);
  return packets;
}

void Cc1200Fake::setInputPowerDbm(float dbm) {
  inputPowerDbm_ = dbm;
  updateGpio();
}

// --- GPIO ---

bool Cc1200Fake::signalLevel(uint8_t iocfg) const {
  bool level = false;
  switch (iocfg & cc::kGpioSignalMask) {
    case cc::kGpioRxFifoThr: {
      const std::size_t threshold = cellValue(at(cc::Register::FIFO_CFG)) & 0x7FU;
      level = rxFifo_.size() > threshold;
      break;
    }
    case cc::kGpioRxFifoOverflow:
      level = state_ == FakeRadioState::RxFifoErr;
      break;
    case cc::kGpioTxFifoUnderflow:
      level = state_ == FakeRadioState::TxFifoErr;
      break;
    case cc::kGpioPktSyncRxTx:
      level = syncActive_;
      break;
    case cc::kGpioCarrierSense: {
      const int8_t threshold = static_cast<int8_t>(cellValue(at(cc::Register::AGC_CS_THR)));
      level = state_ == FakeRadioState::Rx &&
              reportedRssiSixteenths(inputPowerDbm_) > static_cast<int16_t>(threshold) * 16;
      break;
    }
    case cc::kGpioRx0Tx1Cfg:
      level = state_ == FakeRadioState::Tx;
      break;
    case cc::kGpioHighZ:
      return true;  // undriven: the board's pull-up wins, inversion does not apply
    case cc::kGpioChipRdyn:
      level = notReadyReads_ > 0 || asleep_;
      break;
    case cc::kGpioHw0:
    default:
      // HW0, and the signals the fake does not model, read low.
      level = false;
      break;
  }
  return (iocfg & cc::kGpioInvert) != 0 ? !level : level;
}

bool Cc1200Fake::gpio0() const { return signalLevel(cellValue(at(cc::Register::IOCFG0))); }

void Cc1200Fake::setSync(bool active) {
  syncActive_ = active;
  updateGpio();
}

void Cc1200Fake::updateGpio() {
  const bool level = gpio0();
  if (level != lastGpio0_) {
    lastGpio0_ = level;
    ++gpio0Edges_;
    if (gpio0Listener_) {
      gpio0Listener_(level);
    }
  }
}

}  // namespace host
