// boards/robot_mega2560/board.cpp — initialisation and interrupt routing of the robot board.
// SPDX-License-Identifier: Apache-2.0
#include "board.hpp"

#include <avr/interrupt.h>

#include "kernel/port.hpp"

PN_AVR_USART_ISRS(0, board::ConsoleUart)
PN_AVR_ADC_ISR(board::Adc)
PN_AVR_TWI_ISR(board::ImuTwi)

namespace board {
namespace {

// The wiring the vectors below route, checked against the pin map (board.hpp): a pin moved to a
// line without that interrupt fails here.
static_assert(avr::extIntOf<Encoder1A>() == 4, "encoder 1 A is routed as INT4");
static_assert(avr::extIntOf<Encoder2A>() == 5, "encoder 2 A is routed as INT5");
static_assert(avr::extIntOf<Encoder3A>() == 3, "encoder 3 A is routed as INT3");
static_assert(avr::pinChangeGroupOf<Encoder1B>() == 2 && avr::pinChangeGroupOf<Encoder2B>() == 2 &&
                  avr::pinChangeGroupOf<Encoder3B>() == 2,
              "the B channels share the PCINT2 vector (port K)");
static_assert(avr::extIntOf<RadioIrq>() == kRadioInt, "the radio's GPIO0 is routed as INT2");
static_assert(avr::pinChangeGroupOf<ImuInt>() == kImuPinChangeGroup, "IMU INT on PCINT0");
// The PWM pins against the timer channels that drive them (MotorTimer = Timer4, the pump's
// clock Timer5 channel A, its amplitude DAC Timer3 channel A).
static_assert(avr::isPwmOutput<Motor1Pwm>(MotorTimer::kTimer, avr::PwmChannel::A),
              "motor 1 PWM is OC4A");
static_assert(avr::isPwmOutput<Motor2Pwm>(MotorTimer::kTimer, avr::PwmChannel::B),
              "motor 2 PWM is OC4B");
static_assert(avr::isPwmOutput<Motor3Pwm>(MotorTimer::kTimer, avr::PwmChannel::C),
              "motor 3 PWM is OC4C");
static_assert(avr::isPwmOutput<PumpClock>(PumpClockTimer::kTimer, avr::PwmChannel::A),
              "pump clock is OC5A");
static_assert(avr::isPwmOutput<PumpAmplitude>(PumpAmplitudeTimer::kTimer, avr::PwmChannel::A),
              "pump amplitude is OC3A");

// One guard per edge vector: each A channel's INTn, and port K's pin-change group for the three B
// channels together (docs/kernel.md, "Interrupt storms").
drivers::EdgeRateGuard encoderGuards[kEncoderEdgeSources] = {
    {kEncoderChannelMaxEdgesPerWindow, kEncoderStormHoldOffWindows},
    {kEncoderChannelMaxEdgesPerWindow, kEncoderStormHoldOffWindows},
    {kEncoderChannelMaxEdgesPerWindow, kEncoderStormHoldOffWindows},
    {3 * kEncoderChannelMaxEdgesPerWindow, kEncoderStormHoldOffWindows}};

template <uint8_t kInt>
void enableEncoderInterrupt() {
  avr::ExternalInterrupt<kInt>::enable(avr::Sense::AnyEdge);
}

// The B channels' levels at the previous port-K pin change: the vector decodes only the encoders
// whose B pin changed (an A edge has its own vector), a third of the work of decoding all three.
static_assert(Encoder1B::kBit != Encoder2B::kBit && Encoder2B::kBit != Encoder3B::kBit &&
                  Encoder1B::kBit != Encoder3B::kBit,
              "three B channels on three pins");
volatile uint8_t lastEncoderBPins = 0;

void enableEncoderPinChanges() {
  lastEncoderBPins = Encoder1B::readPort();
  avr::PinChangeGroup<2>::enablePins(Encoder1B::kMask | Encoder2B::kMask | Encoder3B::kMask);
}

}  // namespace
}  // namespace board

// Channel A of each encoder has its own edge interrupt; the three B channels share port K's
// pin-change vector, which lets every encoder look (an unchanged one decodes to no step). A
// source that storms is masked at once, before it decodes the edge.
#define PN_ENCODER_A_ISR(n, guard, Encoder)                                \
  ISR(INT##n##_vect) {                                                     \
    if (!board::encoderGuards[guard].admit(kernel::port::cycleWindow())) { \
      avr::ExternalInterrupt<n>::disable();                                \
    }                                                                      \
    Encoder::onEdgeIsr();                                                  \
  }
PN_ENCODER_A_ISR(4, 0, board::Encoder1)
PN_ENCODER_A_ISR(5, 1, board::Encoder2)
PN_ENCODER_A_ISR(3, 2, board::Encoder3)
ISR(PCINT2_vect) {
  if (!board::encoderGuards[3].admit(kernel::port::cycleWindow())) {
    avr::PinChangeGroup<2>::disableGroup();
  }
  const uint8_t pins = board::Encoder1B::readPort();
  const uint8_t changed = static_cast<uint8_t>(pins ^ board::lastEncoderBPins);
  board::lastEncoderBPins = pins;
  if ((changed & board::Encoder1B::kMask) != 0) {
    board::Encoder1::onEdgeIsr();
  }
  if ((changed & board::Encoder2B::kMask) != 0) {
    board::Encoder2::onEdgeIsr();
  }
  if ((changed & board::Encoder3B::kMask) != 0) {
    board::Encoder3::onEdgeIsr();
  }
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
  enableEncoderInterrupt<4>();
  enableEncoderInterrupt<5>();
  enableEncoderInterrupt<3>();
  enableEncoderPinChanges();

  Adc::initialize(kAdcChannels);
  sei();
}

bool serviceEncoderGuards() {
  const uint8_t window = kernel::port::cycleWindow();
  if (encoderGuards[0].retry(window)) {
    enableEncoderInterrupt<4>();
  }
  if (encoderGuards[1].retry(window)) {
    enableEncoderInterrupt<5>();
  }
  if (encoderGuards[2].retry(window)) {
    enableEncoderInterrupt<3>();
  }
  if (encoderGuards[3].retry(window)) {
    enableEncoderPinChanges();
  }
  bool isAnyTripped = false;
  for (const drivers::EdgeRateGuard& guard : encoderGuards) {
    isAnyTripped = isAnyTripped || guard.isTripped();
  }
  return isAnyTripped;
}

uint8_t encoderStorms(uint8_t source) { return encoderGuards[source].trips(); }

namespace {
avr::InterruptHook radioHook = {&avr::InterruptHook::ignore, nullptr};
avr::InterruptHook imuHook = {&avr::InterruptHook::ignore, nullptr};
}  // namespace

void attachRadioInterrupt(void (*isr)(void*), void* context) { radioHook = {isr, context}; }
void attachImuInterrupt(void (*isr)(void*), void* context) { imuHook = {isr, context}; }

void enableRadioInterrupt() {
  RadioIrq::setInput();
  avr::ExternalInterrupt<kRadioInt>::enable(avr::Sense::FallingEdge);
}

void enableImuInterrupt() {
  ImuInt::setInput();
  avr::PinChangeGroup<kImuPinChangeGroup>::enablePins(ImuInt::kMask);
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

ISR(INT2_vect) { board::radioHook(); }
ISR(PCINT0_vect) { board::imuHook(); }
