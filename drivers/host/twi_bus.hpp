// drivers/host/twi_bus.hpp — a host TWI (I2C) bus that routes master transactions byte by byte
// to device models by address, with wire timing on the virtual clock and bus fault injection.
// SPDX-License-Identifier: Apache-2.0
//
// host::FakeTwi<Slot> is a static bus type (drivers/bus/twi.hpp) bound to the TwiBus attached to
// `Slot`, so a driver template runs unchanged on it. A transaction is played against the device
// at start(); poll() reports it Busy until its wire time at the bus clock has passed on
// kernel::port::cycles() (the host port's virtual clock), and enforces the same timeout as
// avr::TwiMaster (drivers::twiTimeoutCycles()).
#pragma once

#include <stdint.h>

#include <deque>
#include <map>
#include <vector>

#include "drivers/bus/twi.hpp"

namespace host {

/// A device on a host TWI bus, seen from the wire. The bus calls these in bus order.
class TwiDevice {
 public:
  virtual ~TwiDevice() = default;
  /// START (or repeated START) and this device's address with R/W: true = ACK.
  virtual bool onAddress(bool isRead) = 0;
  /// A data byte written by the master: true = ACK.
  virtual bool onWrite(uint8_t byte) = 0;
  /// A data byte the master reads; `isLast`: the master will NOT ACK it.
  virtual uint8_t onRead(bool isLast) = 0;
  /// STOP: the transaction is over.
  virtual void onStop() = 0;
};

/// One transaction as it went over the wire (for tests asserting exact bus bytes).
struct TwiTransaction {
  uint8_t address;
  std::vector<uint8_t> written;  ///< data bytes the master sent (ACKed or the NACKed one)
  std::vector<uint8_t> read;     ///< data bytes the master received
  uint8_t requestedReadLength;
  drivers::TwiStatus result;
};

/// The bus: devices by 7-bit address, the master side that FakeTwi forwards to, faults.
class TwiBus {
 public:
  /// @param sclHz bus clock used for wire timing and the timeout (default 400 kHz).
  explicit TwiBus(uint32_t sclHz = 400000UL) : sclHz_(sclHz) {}

  /// Puts `device` at `address` (nullptr removes it). The device must outlive its attachment.
  void attach(uint8_t address, TwiDevice* device);

  // --- master side (drivers::TwiMasterArchetype semantics) ---
  void initialize();
  bool start(uint8_t address, const uint8_t* tx, uint8_t txLength, uint8_t* rx, uint8_t rxLength);
  drivers::TwiStatus poll();
  drivers::TwiStatus status() const { return status_; }
  drivers::TwiErrors errors() const { return errors_; }

  // --- faults ---
  /// SCL or SDA held low: transactions never finish, so the master's timeout ends each one
  /// (and counts a peripheral reset); the reset does not cure it while set.
  void setStalled(bool isStalled) { isStalled_ = isStalled; }
  /// The next `count` transactions lose arbitration right after START (no device sees them).
  void injectArbitrationLoss(uint8_t count = 1) { arbitrationLosses_ = count; }
  /// The next `count` transactions end in a bus error (misplaced START/STOP) after START.
  void injectBusError(uint8_t count = 1) { busErrors_ = count; }

  // --- inspection ---
  uint32_t sclHz() const { return sclHz_; }
  /// The latest transactions started since construction or clearLog(), oldest first: at most
  /// logLimit() of them, so that a long native or SIL run stays in flat memory (a log of every
  /// transaction grew by about 25 KB per simulated second).
  const std::deque<TwiTransaction>& log() const { return log_; }
  void clearLog() { log_.clear(); }
  /// Keeps at most `limit` transactions in log() (0: none), dropping the oldest.
  void setLogLimit(std::size_t limit);
  std::size_t logLimit() const { return logLimit_; }
  /// Transactions started since construction (whatever the log kept).
  uint64_t transactionCount() const { return transactionCount_; }

  /// log()'s default bound: more than any unit test's transactions, a few hundred KB at most.
  static constexpr std::size_t kDefaultLogLimit = 1024;

 private:
  void play(const uint8_t* tx, uint8_t txLength, uint8_t* rx, uint8_t rxLength);
  void count(drivers::TwiStatus result);

  uint32_t sclHz_;
  std::map<uint8_t, TwiDevice*> devices_;
  std::deque<TwiTransaction> log_;
  std::size_t logLimit_ = kDefaultLogLimit;
  uint64_t transactionCount_ = 0;
  TwiTransaction current_ = {};  ///< the transaction on the wire (copied into the log)
  drivers::TwiStatus status_ = drivers::TwiStatus::Idle;
  drivers::TwiStatus pendingResult_ = drivers::TwiStatus::Idle;
  drivers::TwiErrors errors_ = {0, 0, 0, 0, 0, 0, 0};
  uint32_t startCycles_ = 0;
  uint32_t wireCycles_ = 0;
  uint32_t timeoutCycles_ = 0;
  bool isStalled_ = false;
  uint8_t arbitrationLosses_ = 0;
  uint8_t busErrors_ = 0;
};

/// Static TWI master type (drivers/bus/twi.hpp) bound to the TwiBus attached to `Slot`.
template <uint8_t Slot>
struct FakeTwi {
  static constexpr uint32_t kClockHz = 400000UL;
  static TwiBus* bus;
  static void initialize() { bus->initialize(); }
  static bool start(uint8_t address, const uint8_t* tx, uint8_t txLength, uint8_t* rx,
                    uint8_t rxLength) {
    return bus->start(address, tx, txLength, rx, rxLength);
  }
  static drivers::TwiStatus poll() { return bus->poll(); }
  static drivers::TwiStatus status() { return bus->status(); }
  static drivers::TwiErrors errors() { return bus->errors(); }
};
template <uint8_t Slot>
TwiBus* FakeTwi<Slot>::bus = nullptr;

/// Attaches `bus` to `Slot` (nullptr detaches). The bus must outlive its use by drivers.
template <uint8_t Slot>
void attachTwiBus(TwiBus* bus) {
  FakeTwi<Slot>::bus = bus;
}

}  // namespace host
