// drivers/avr/ext_interrupt.hpp — ATmega2560 external interrupts INT0..INT7 and the three
// pin-change groups PCINT0..23.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

#include "drivers/avr/gpio.hpp"

namespace avr {

/// The external interrupt INTn a pin can raise, or -1 (datasheet table 13-1: INT0..3 on PD0..3,
/// INT4..7 on PE4..7). Boards derive their vectors from their pin types and static_assert the
/// vector they route, so a pin moved to a line without that interrupt fails to compile.
template <typename P>
constexpr int8_t extIntOf() {
  return P::PortType::kPin == PortD::kPin && P::kBit <= 3   ? static_cast<int8_t>(P::kBit)
         : P::PortType::kPin == PortE::kPin && P::kBit >= 4 ? static_cast<int8_t>(P::kBit)
                                                            : static_cast<int8_t>(-1);
}

/// The pin-change group (0..2) a pin belongs to, or -1: PCINT0..7 = PB0..7, PCINT8 = PE0 and
/// PCINT9..15 = PJ0..6, PCINT16..23 = PK0..7.
template <typename P>
constexpr int8_t pinChangeGroupOf() {
  return P::PortType::kPin == PortB::kPin                   ? 0
         : P::PortType::kPin == PortE::kPin && P::kBit == 0 ? 1
         : P::PortType::kPin == PortJ::kPin && P::kBit <= 6 ? 1
         : P::PortType::kPin == PortK::kPin                 ? 2
                                                            : -1;
}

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

/// An app's interrupt body and the object it belongs to, for a vector the board defines: the
/// board calls it, the app attaches it (before the interrupt is enabled). Until then it does
/// nothing.
struct InterruptHook {
  void (*isr)(void*);
  void* context;
  static void ignore(void*) {}
  void operator()() const { isr(context); }
};

}  // namespace avr

/// Routes INTn's vector to `handler()` (a static function, e.g. Encoder::onEdgeIsr).
#define PN_AVR_EXTINT_ISR(n, handler) \
  ISR(INT##n##_vect) { handler(); }
/// Routes PCINTg's vector to `handler()`.
#define PN_AVR_PCINT_ISR(g, handler) \
  ISR(PCINT##g##_vect) { handler(); }
