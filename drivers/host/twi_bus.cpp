// drivers/host/twi_bus.cpp — host TWI bus: byte-wise routing, wire timing, timeout, faults.
// SPDX-License-Identifier: Apache-2.0
#include "drivers/host/twi_bus.hpp"

#include "kernel/port.hpp"

namespace host {

void TwiBus::attach(uint8_t address, TwiDevice* device) {
  if (device == nullptr) {
    devices_.erase(address);
  } else {
    devices_[address] = device;
  }
}

void TwiBus::initialize() { status_ = drivers::TwiStatus::Idle; }

bool TwiBus::start(uint8_t address, const uint8_t* tx, uint8_t txLength, uint8_t* rx,
                   uint8_t rxLength) {
  if (status_ == drivers::TwiStatus::Busy || (txLength == 0U && rxLength == 0U)) {
    return false;
  }
  current_ = TwiTransaction{};
  current_.address = static_cast<uint8_t>(address & 0x7FU);
  current_.requestedReadLength = rxLength;
  current_.result = drivers::TwiStatus::Busy;
  status_ = drivers::TwiStatus::Busy;
  startCycles_ = kernel::port::cycles();
  timeoutCycles_ = drivers::twiTimeoutCycles(txLength, rxLength, sclHz_);
  if (isStalled_) {
    pendingResult_ = drivers::TwiStatus::Busy;  // never finishes: poll() times it out
  } else {
    play(tx, txLength, rx, rxLength);
  }
  ++transactionCount_;
  if (logLimit_ > 0U) {
    log_.push_back(current_);
    while (log_.size() > logLimit_) {
      log_.pop_front();
    }
  }
  return true;
}

void TwiBus::setLogLimit(std::size_t limit) {
  logLimit_ = limit;
  while (log_.size() > logLimit_) {
    log_.pop_front();
  }
}

void TwiBus::play(const uint8_t* tx, uint8_t txLength, uint8_t* rx, uint8_t rxLength) {
  TwiTransaction& transaction = current_;
  // Bits that went over the wire before the transaction ended, for its duration.
  uint16_t bits = 2U;
  auto finish = [&](drivers::TwiStatus result) {
    pendingResult_ = result;
    wireCycles_ = static_cast<uint32_t>(bits) * (kernel::port::kCyclesPerSecond / sclHz_);
  };
  if (arbitrationLosses_ > 0U) {
    --arbitrationLosses_;
    bits = static_cast<uint16_t>(bits + 9U);
    finish(drivers::TwiStatus::ArbitrationLost);
    return;
  }
  if (busErrors_ > 0U) {
    --busErrors_;
    finish(drivers::TwiStatus::BusError);
    return;
  }
  const auto found = devices_.find(transaction.address);
  TwiDevice* device = found == devices_.end() ? nullptr : found->second;
  if (txLength > 0U) {
    bits = static_cast<uint16_t>(bits + 9U);
    if (device == nullptr || !device->onAddress(false)) {
      finish(drivers::TwiStatus::AddressNack);
      return;
    }
    for (uint8_t i = 0; i < txLength; ++i) {
      bits = static_cast<uint16_t>(bits + 9U);
      transaction.written.push_back(tx[i]);
      if (!device->onWrite(tx[i])) {
        device->onStop();
        finish(drivers::TwiStatus::DataNack);
        return;
      }
    }
  }
  if (rxLength > 0U) {
    bits = static_cast<uint16_t>(bits + 9U + (txLength > 0U ? 1U : 0U));
    if (device == nullptr || !device->onAddress(true)) {
      if (device != nullptr) {
        device->onStop();
      }
      finish(drivers::TwiStatus::AddressNack);
      return;
    }
    for (uint8_t i = 0; i < rxLength; ++i) {
      bits = static_cast<uint16_t>(bits + 9U);
      rx[i] = device->onRead(i + 1U == rxLength);
      transaction.read.push_back(rx[i]);
    }
  }
  device->onStop();
  finish(drivers::TwiStatus::Done);
}

drivers::TwiStatus TwiBus::poll() {
  if (status_ != drivers::TwiStatus::Busy) {
    return status_;
  }
  const uint32_t elapsedCycles = kernel::port::cycles() - startCycles_;
  drivers::TwiStatus result = drivers::TwiStatus::Busy;
  if (pendingResult_ != drivers::TwiStatus::Busy && elapsedCycles >= wireCycles_) {
    result = pendingResult_;
  } else if (elapsedCycles > timeoutCycles_) {
    result = drivers::TwiStatus::Timeout;
    if (errors_.peripheralResets != UINT16_MAX) {
      ++errors_.peripheralResets;
    }
  }
  if (result != drivers::TwiStatus::Busy) {
    count(result);
    status_ = result;
    current_.result = result;
    if (!log_.empty()) {
      log_.back().result = result;  // the back is the transaction that just ended
    }
  }
  return status_;
}

void TwiBus::count(drivers::TwiStatus result) {
  uint16_t* counter = nullptr;
  switch (result) {
    case drivers::TwiStatus::AddressNack:
      counter = &errors_.addressNacks;
      break;
    case drivers::TwiStatus::DataNack:
      counter = &errors_.dataNacks;
      break;
    case drivers::TwiStatus::ArbitrationLost:
      counter = &errors_.arbitrationLosses;
      break;
    case drivers::TwiStatus::BusError:
      counter = &errors_.busErrors;
      break;
    case drivers::TwiStatus::Timeout:
      counter = &errors_.timeouts;
      break;
    default:
      break;
  }
  if (counter != nullptr && *counter != UINT16_MAX) {
    ++*counter;
  }
}

}  // namespace host
