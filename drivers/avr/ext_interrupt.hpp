// drivers/avr/ext_interrupt.hpp — ATmega2560 external interrupts INT0..INT7 and the three
// pin-change groups PCINT0..23.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

namespace avr {

/// ISCn1:ISCn0 sense codes (datasheet "EICRA/EICRB").
enum class Sense : uint8_t { LowLevel = 0, AnyEdge = 1, FallingEdge = 2, RisingEdge = 3 };

/// INTn. INT0/INT1 share D21/D20 with TWI and INT6/INT7 are not broken out on the Mega.
template <uint8_t N>
class ExternalInterrupt {
  static_assert(N < 8, "INT0..INT7");

 public:
  /// Sets the sense, clears a stale flag, then enables. The vector must be routed with
  /// PN_AVR_EXTINT_ISR(N, handler).
  static void enable(Sense sense) {
    volatile uint8_t& control = N < 4 ? EICRA : EICRB;
    constexpr uint8_t kShift = 2 * (N % 4);
    control =
        static_cast<uint8_t>((control & ~(3U << kShift)) | (static_cast<uint8_t>(sense) << kShift));
    EIFR = _BV(N);  // write 1 to clear
    EIMSK |= _BV(N);
  }
  static void disable() { EIMSK &= static_cast<uint8_t>(~_BV(N)); }
  static bool isEnabled() { return (EIMSK & _BV(N)) != 0; }
};

/// Pin-change group G (0: port B, 1: PE0 + PJ0..6, 2: port K). One vector per group: the ISR
/// compares the port with its previous value to find the pins that changed.
template <uint8_t G>
class PinChangeGroup {
  static_assert(G < 3, "PCINT groups 0..2");

 public:
  /// Adds the pins in `mask` (bit i = PCINT(8G + i)) and enables the group.
  static void enablePins(uint8_t mask) {
    maskRegister() |= mask;
    PCIFR = _BV(G);
    PCICR |= _BV(G);
  }
  /// Masks the whole group at once (its pin masks stay): ISR-safe, one instruction.
  static void disableGroup() { PCICR &= static_cast<uint8_t>(~_BV(G)); }
  static void disablePins(uint8_t mask) {
    maskRegister() &= static_cast<uint8_t>(~mask);
    if (maskRegister() == 0) {
      PCICR &= static_cast<uint8_t>(~_BV(G));
    }
  }

 private:
  static volatile uint8_t& maskRegister() { return _SFR_MEM8(0x6B + G); }  // PCMSK0..2
};

}  // namespace avr

/// Routes INTn's vector to `handler()` (a static function, e.g. Encoder::onEdgeIsr).
#define PN_AVR_EXTINT_ISR(n, handler) \
  ISR(INT##n##_vect) { handler(); }
/// Routes PCINTg's vector to `handler()`.
#define PN_AVR_PCINT_ISR(g, handler) \
  ISR(PCINT##g##_vect) { handler(); }
