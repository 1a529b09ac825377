// boards/relay_mega2560/board.cpp — initialisation and interrupt routing of the relay board.
// SPDX-License-Identifier: Apache-2.0
#include "board.hpp"

#include <avr/interrupt.h>

PN_AVR_USART_ISRS(0, board::ConsoleUart)

namespace board {

void initialize(int, char**) {
  StatusLed::setOutput();
  AatCs::set();
  AatCs::setOutput();
  DetCs::set();
  DetCs::setOutput();
  AatReset::set();
  AatReset::setOutput();
  DetReset::set();
  DetReset::setOutput();
  ConsoleUart::initialize(kConsoleBaud);
  RadioSpi::initialize();
  sei();
}

namespace {
avr::InterruptHook aatHook = {&avr::InterruptHook::ignore, nullptr};
avr::InterruptHook detHook = {&avr::InterruptHook::ignore, nullptr};
}  // namespace

void attachAatInterrupt(void (*isr)(void*), void* context) { aatHook = {isr, context}; }
void attachDetInterrupt(void (*isr)(void*), void* context) { detHook = {isr, context}; }

void enableAatInterrupt() {
  AatIrq::setInput();
  avr::ExternalInterrupt<kAatInt>::enable(avr::Sense::FallingEdge);
}

void enableDetInterrupt() {
  DetIrq::setInput();
  avr::ExternalInterrupt<kDetInt>::enable(avr::Sense::FallingEdge);
}

uint8_t consoleWrite(const char* data, uint8_t length) {
  return ConsoleUart::write(reinterpret_cast<const uint8_t*>(data), length);
}

bool consoleRead(uint8_t& byte) { return ConsoleUart::read(byte); }

uint16_t consoleInputLost() {
  const avr::UsartErrors errors = ConsoleUart::errors();
  return static_cast<uint16_t>(errors.rxDropped + errors.overrun);
}

}  // namespace board

ISR(INT4_vect) { board::aatHook(); }
ISR(INT5_vect) { board::detHook(); }
