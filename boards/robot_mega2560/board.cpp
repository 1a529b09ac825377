// boards/robot_mega2560/board.cpp — initialisation and interrupt routing of the robot board.
// SPDX-License-Identifier: Apache-2.0
#include "board.hpp"

#include <avr/interrupt.h>

PN_AVR_USART_ISRS(0, board::ConsoleUart)
PN_AVR_ADC_ISR(board::Adc)
PN_AVR_TWI_ISR(board::ImuTwi)

// Channel A of each encoder has its own edge interrupt; the three B channels share port K's
// pin-change vector, which lets every encoder look (an unchanged one decodes to no step).
PN_AVR_EXTINT_ISR(4, board::Encoder1::onEdgeIsr)
PN_AVR_EXTINT_ISR(5, board::Encoder2::onEdgeIsr)
PN_AVR_EXTINT_ISR(3, board::Encoder3::onEdgeIsr)
ISR(PCINT2_vect) {
  board::Encoder1::onEdgeIsr();
  board::Encoder2::onEdgeIsr();
  board::Encoder3::onEdgeIsr();
}

namespace board {

void initialize(int, char**) {
  StatusLed::setOutput();
  // Outputs that drive hardware start in their safe state: motors disabled, pump off, radio
  // deselected and held out of reset.
  Motors::initialize();
  PumpEnable::reset();
  PumpEnable::setOutput();
  PumpClock::reset();
  PumpClock::setOutput();
  RadioCs::set();
  RadioCs::setOutput();
  RadioReset::set();
  RadioReset::setOutput();
  Motor1Pwm::reset();
  Motor1Pwm::setOutput();
  Motor2Pwm::reset();
  Motor2Pwm::setOutput();
  Motor3Pwm::reset();
  Motor3Pwm::setOutput();
  MotorTimer::initialize();
  PumpAmplitude::reset();
  PumpAmplitude::setOutput();
  PumpAmplitudeTimer::initialize();
  PumpDac::initialize();

  ConsoleUart::initialize(kConsoleBaud);
  RadioSpi::initialize();
  ImuTwi::initialize();

  Encoder1::initialize();
  Encoder2::initialize();
  Encoder3::initialize();
  avr::ExternalInterrupt<4>::enable(avr::Sense::AnyEdge);
  avr::ExternalInterrupt<5>::enable(avr::Sense::AnyEdge);
  avr::ExternalInterrupt<3>::enable(avr::Sense::AnyEdge);
  avr::PinChangeGroup<2>::enablePins(Encoder1B::kMask | Encoder2B::kMask | Encoder3B::kMask);

  Adc::initialize(kAdcChannels);
  sei();
}

void enableRadioInterrupt() {
  RadioIrq::setInput();
  avr::ExternalInterrupt<2>::enable(avr::Sense::FallingEdge);
}

void enableImuInterrupt() {
  ImuInt::setInput();
  avr::PinChangeGroup<0>::enablePins(ImuInt::kMask);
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
