// drivers/avr/gpio.hpp — ATmega2560 GPIO pins as types: Pin<PortB, 7> compiles to sbi/cbi.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/io.h>
#include <stdint.h>

namespace avr {

/// A port is described by the data-space address of its PINx register; DDRx and PORTx follow
/// at +1 and +2 on every ATmega2560 port (datasheet "Register Description" of I/O-Ports).
template <uint16_t PinRegister>
struct PortAt {
  static constexpr uint16_t kPin = PinRegister;
  static constexpr uint16_t kDdr = PinRegister + 1;
  static constexpr uint16_t kPort = PinRegister + 2;
};
using PortA = PortAt<0x20>;
using PortB = PortAt<0x23>;
using PortC = PortAt<0x26>;
using PortD = PortAt<0x29>;
using PortE = PortAt<0x2C>;
using PortF = PortAt<0x2F>;
using PortG = PortAt<0x32>;
using PortH = PortAt<0x100>;
using PortJ = PortAt<0x103>;
using PortK = PortAt<0x106>;
using PortL = PortAt<0x109>;

/// One pin. All functions are static, inline and ISR-safe on ports A..G (single sbi/cbi);
/// on ports H..L a read-modify-write is not atomic: change those pins from one context only.
template <typename Port, uint8_t Bit>
struct Pin {
  static_assert(Bit < 8, "a port has eight pins");
  static constexpr uint8_t kMask = static_cast<uint8_t>(1U << Bit);
  using PortType = Port;
  static constexpr uint8_t kBit = Bit;

  static void setOutput() { reg(Port::kDdr) |= kMask; }
  static void setInput() { reg(Port::kDdr) &= static_cast<uint8_t>(~kMask); }
  static void setInputPullUp() {
    setInput();
    set();
  }
  static void set() { reg(Port::kPort) |= kMask; }
  static void reset() { reg(Port::kPort) &= static_cast<uint8_t>(~kMask); }
  static void set(bool isHigh) { isHigh ? set() : reset(); }
  /// Writing 1 to PINx toggles PORTx (datasheet "Toggling the Pin"): one instruction.
  static void toggle() { reg(Port::kPin) = kMask; }
  static bool read() { return (reg(Port::kPin) & kMask) != 0; }
  /// All eight pins of this pin's port (PINx), for an ISR that serves several pins at once.
  static uint8_t readPort() { return reg(Port::kPin); }

 private:
  static volatile uint8_t& reg(uint16_t address) { return _SFR_MEM8(address); }
};

}  // namespace avr
