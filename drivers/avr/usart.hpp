// drivers/avr/usart.hpp — ATmega2560 USART0..3 with interrupt-driven receive and transmit rings.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

#include "kernel/critical_section.hpp"
#include "kernel/spsc_ring.hpp"

namespace avr {

/// Data-space base address of USARTn (UCSRnA); the other registers follow at fixed offsets.
template <uint8_t N>
struct UsartBase;
template <>
struct UsartBase<0> {
  static constexpr uint16_t kAddress = 0xC0;
};
template <>
struct UsartBase<1> {
  static constexpr uint16_t kAddress = 0xC8;
};
template <>
struct UsartBase<2> {
  static constexpr uint16_t kAddress = 0xD0;
};
template <>
struct UsartBase<3> {
  static constexpr uint16_t kAddress = 0x130;
};

/// Error counters of one USART (saturating at 65535).
struct UsartErrors {
  uint16_t framing;    ///< FEn: stop bit not found
  uint16_t overrun;    ///< DORn: a byte was lost in hardware before the ISR read UDRn
  uint16_t parity;     ///< UPEn
  uint16_t rxDropped;  ///< receive ring full: the task did not drain it in time
};

/// USARTn, 8N1. Use PN_AVR_USART_ISRS(n) once in the board's .cpp to route the vectors.
/// @tparam RxCapacity, TxCapacity ring sizes, powers of two up to 128.
template <uint8_t N, uint8_t RxCapacity = 64, uint8_t TxCapacity = 128>
class Usart {
 public:
  /// Sets the baud rate (U2X on, as the Mega's 16U2 does) and enables RX, TX and the RX ISR.
  /// 250 k, 500 k and 1 M baud are exact at 16 MHz; 115200 is 2.1 % fast (hardware.md 3.6).
  static void initialize(uint32_t baud) {
    const uint16_t ubrr = static_cast<uint16_t>((F_CPU / 8UL + baud / 2UL) / baud - 1UL);
    reg(kUbrrH) = static_cast<uint8_t>(ubrr >> 8);
    reg(kUbrrL) = static_cast<uint8_t>(ubrr);
    reg(kUcsrA) = _BV(U2X0);
    reg(kUcsrC) = _BV(UCSZ01) | _BV(UCSZ00);
    reg(kUcsrB) = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
  }

  /// Queues up to `length` bytes for sending; returns how many fit. Never blocks. Not ISR-safe
  /// (one producer: the task that owns this port).
  static uint8_t write(const uint8_t* data, uint8_t length) {
    const uint8_t accepted = tx_.pushSome(data, length);
    if (accepted != 0) {
      reg(kUcsrB) |= _BV(UDRIE0);
    }
    return accepted;
  }

  /// Free space in the transmit ring.
  static uint8_t writable() { return static_cast<uint8_t>(TxCapacity - tx_.size()); }

  /// Takes one received byte; false when none is waiting. Never blocks.
  static bool read(uint8_t& byte) { return rx_.pop(byte); }

  static UsartErrors errors() {
    kernel::CriticalSection lock;
    UsartErrors copy = errors_;
    copy.rxDropped = rx_.overflows();
    return copy;
  }

  /// RX-complete ISR body: status before data, as the flags belong to the byte in UDRn.
  __attribute__((always_inline)) static void onReceiveIsr() {
    const uint8_t status = reg(kUcsrA);
    const uint8_t byte = reg(kUdr);
    if ((status & _BV(FE0)) != 0) {
      count(errors_.framing);
      return;
    }
    if ((status & _BV(UPE0)) != 0) {
      count(errors_.parity);
      return;
    }
    if ((status & _BV(DOR0)) != 0) {
      count(errors_.overrun);  // the byte in hand is good; an earlier one was lost
    }
    rx_.push(byte);
  }

  /// Data-register-empty ISR body: next byte out, or stop the interrupt when the ring is empty.
  __attribute__((always_inline)) static void onDataRegisterEmptyIsr() {
    uint8_t byte;
    if (tx_.pop(byte)) {
      reg(kUdr) = byte;
    } else {
      reg(kUcsrB) &= static_cast<uint8_t>(~_BV(UDRIE0));
    }
  }

 private:
  static constexpr uint16_t kUcsrA = UsartBase<N>::kAddress;
  static constexpr uint16_t kUcsrB = kUcsrA + 1;
  static constexpr uint16_t kUcsrC = kUcsrA + 2;
  static constexpr uint16_t kUbrrL = kUcsrA + 4;
  static constexpr uint16_t kUbrrH = kUcsrA + 5;
  static constexpr uint16_t kUdr = kUcsrA + 6;

  static volatile uint8_t& reg(uint16_t address) { return _SFR_MEM8(address); }
  static void count(uint16_t& counter) {
    if (counter != UINT16_MAX) {
      ++counter;
    }
  }

  static kernel::SpscRing<uint8_t, RxCapacity> rx_;
  static kernel::SpscRing<uint8_t, TxCapacity> tx_;
  static UsartErrors errors_;
};

template <uint8_t N, uint8_t R, uint8_t T>
kernel::SpscRing<uint8_t, R> Usart<N, R, T>::rx_;
template <uint8_t N, uint8_t R, uint8_t T>
kernel::SpscRing<uint8_t, T> Usart<N, R, T>::tx_;
template <uint8_t N, uint8_t R, uint8_t T>
UsartErrors Usart<N, R, T>::errors_ = {};

}  // namespace avr

/// Routes USARTn's vectors to the Usart type `UsartType` (a board alias of avr::Usart<n, ...>).
#define PN_AVR_USART_ISRS(n, UsartType)                  \
  ISR(USART##n##_RX_vect) { UsartType::onReceiveIsr(); } \
  ISR(USART##n##_UDRE_vect) { UsartType::onDataRegisterEmptyIsr(); }
