// hil/simavr/mpu6050_model.cpp — MPU-6050 and encoder signals for the simavr runner (see
// mpu6050_model.hpp).
// SPDX-License-Identifier: GPL-3.0-or-later
#include "hil/simavr/mpu6050_model.hpp"

#include <cmath>

extern "C" {
#include <simavr/avr_ioport.h>
#include <simavr/avr_twi.h>
#include <simavr/sim_io.h>
#include <simavr/sim_irq.h>
}

namespace pnsim {
namespace {

constexpr double kGravityMps2 = 9.80665;
// ATmega2560 data-space addresses and bits (datasheet 15.2): PCINT2 is vector 11.
constexpr uint16_t kPcifr = 0x3B;
constexpr uint16_t kPcicr = 0x68;
constexpr uint16_t kPcmsk2 = 0x6D;
constexpr uint8_t kPcie2Bit = 2;
constexpr uint8_t kPcint2Vector = 11;
const char* kTwiIrqNames[] = {"8<mpu6050.in", "32>mpu6050.out"};

}  // namespace

void SimavrMpu6050::attach(avr_t* avr, uint8_t address, char intPort, uint8_t intPin,
                           double clockErrorPpm) {
  clockScale_ = 1.0 / (1.0 + clockErrorPpm * 1e-6);
  avr_ = avr;
  address_ = address;
  chip_.setAccelerationMps2(0.0f, 0.0f, static_cast<float>(kGravityMps2));
  chip_.setAngularRateRadPerS(0.004f, -0.002f, 0.001f);
  chip_.setNoiseLsb(3);
  // Two IRQs of our own, as simavr's i2c_eeprom part does: [0] feeds the TWI's input (ACKs and
  // read data), [1] hears its output (start, address, data, stop).
  avr_irq_t* irqs = avr_alloc_irq(&avr->irq_pool, 0, 2, kTwiIrqNames);
  toMaster_ = &irqs[0];
  avr_irq_register_notify(&irqs[1], &SimavrMpu6050::onMasterMessage, this);
  avr_connect_irq(&irqs[0], avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT));
  avr_connect_irq(avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT), &irqs[1]);

  intPin_ = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(intPort), intPin);
  chip_.setIntListener([this](bool level) { avr_raise_irq(intPin_, level ? 1 : 0); });
  avr_raise_irq(intPin_, chip_.intLevel() ? 1 : 0);
  nextSampleCycle_ = static_cast<double>(avr->frequency / 1000);
  avr_cycle_timer_register(avr, avr->frequency / 1000, &SimavrMpu6050::onSampleClock, this);
}

// simavr's TWI master reports each bus event as a message: START with the address byte
// (SLA+R/W), WRITE with a data byte, READ asking for one (ACK set while more are wanted), STOP.
// A slave answers through the TWI's input with ACK, or READ carrying the byte.
void SimavrMpu6050::onMasterMessage(avr_irq_t*, uint32_t value, void* param) {
  auto* self = static_cast<SimavrMpu6050*>(param);
  avr_twi_msg_irq_t message;
  message.u.v = value;
  const uint8_t msg = message.u.twi.msg;
  const uint8_t addressByte = message.u.twi.addr;
  if ((msg & TWI_COND_STOP) != 0U) {
    if (self->isSelected_) {
      self->chip_.onStop();
    }
    self->isSelected_ = false;
  }
  if ((msg & TWI_COND_START) != 0U) {
    self->isSelected_ = false;
    if ((addressByte >> 1) == self->address_ && self->chip_.onAddress((addressByte & 1U) != 0U)) {
      self->isSelected_ = true;
      avr_raise_irq(self->toMaster_, avr_twi_irq_msg(TWI_COND_ACK, addressByte, 1));
    }
  }
  if (!self->isSelected_) {
    return;
  }
  if ((msg & TWI_COND_WRITE) != 0U) {
    if (self->chip_.onWrite(message.u.twi.data)) {
      avr_raise_irq(self->toMaster_, avr_twi_irq_msg(TWI_COND_ACK, addressByte, 1));
    }
  }
  if ((msg & TWI_COND_READ) != 0U) {
    const bool isLast = (msg & TWI_COND_ACK) == 0U;
    const uint8_t byte = self->chip_.onRead(isLast);
    avr_raise_irq(self->toMaster_, avr_twi_irq_msg(TWI_COND_READ, addressByte, byte));
  }
}

// The chip's sample clock: a sample (and data-ready) at the rate SMPLRT_DIV and DLPF_CFG select;
// the fake produces none while asleep.
avr_cycle_count_t SimavrMpu6050::onSampleClock(avr_t* avr, avr_cycle_count_t when, void* param) {
  auto* self = static_cast<SimavrMpu6050*>(param);
  self->chip_.produceSample();
  const uint16_t rateHz = self->chip_.sampleRateHz();
  self->nextSampleCycle_ +=
      static_cast<double>(avr->frequency) * self->clockScale_ / (rateHz == 0 ? 1000.0 : rateHz);
  const auto next = static_cast<avr_cycle_count_t>(self->nextSampleCycle_ + 0.5);
  return next > when ? next : when + 1;
}

void SimavrEncoders::attach(avr_t* avr, const Channel (&pins)[3][2], double edgesPerSecond,
                            double fromS) {
  avr_ = avr;
  bPort_ = pins[0][1].port;
  if (bPort_ == 'K') {
    portKPinChange_.vector = kPcint2Vector;
    portKPinChange_.enable = avr_regbit_t{kPcicr, kPcie2Bit, 1};
    portKPinChange_.raised = avr_regbit_t{kPcifr, kPcie2Bit, 1};
    avr_register_vector(avr, &portKPinChange_);
  }
  isForward_ = edgesPerSecond > 0.0;
  periodCycles_ = static_cast<double>(avr->frequency) / std::fabs(edgesPerSecond);
  for (int w = 0; w < 3; ++w) {
    Wheel& wheel = wheels_[w];
    wheel.owner = this;
    wheel.a = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(pins[w][0].port), pins[w][0].pin);
    wheel.b = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(pins[w][1].port), pins[w][1].pin);
    wheel.position = 0;
    avr_raise_irq(wheel.a, 0);
    avr_raise_irq(wheel.b, 0);
    // The first edges after the firmware has set up its decoders (10 ms), or from `fromS` (the
    // wheels start when the motors do), staggered.
    const double first = (fromS > 0.01 ? fromS : 0.01) * avr->frequency + periodCycles_ * w / 3.0;
    wheel.dueCycles = static_cast<double>(avr->cycle) + first;
    avr_cycle_timer_register(avr, static_cast<avr_cycle_count_t>(first), &SimavrEncoders::onEdge,
                             &wheel);
  }
}

// One edge: the next state on the forward cycle 00, 10, 11, 01 (or the previous one backwards).
// The due times are kept in double, so rates that do not divide the clock keep their mean.
avr_cycle_count_t SimavrEncoders::onEdge(avr_t*, avr_cycle_count_t when, void* param) {
  auto* wheel = static_cast<Wheel*>(param);
  SimavrEncoders* self = wheel->owner;
  wheel->position = static_cast<uint8_t>((wheel->position + (self->isForward_ ? 1U : 3U)) & 3U);
  static const uint8_t kA[4] = {0, 1, 1, 0};
  static const uint8_t kB[4] = {0, 0, 1, 1};
  // Only one channel changes per step: raise just that one.
  const uint8_t previous =
      static_cast<uint8_t>((wheel->position + (self->isForward_ ? 3U : 1U)) & 3U);
  if (kA[previous] != kA[wheel->position]) {
    avr_raise_irq(wheel->a, kA[wheel->position]);
  } else {
    avr_raise_irq(wheel->b, kB[wheel->position]);
    self->raisePinChange(static_cast<uint8_t>(wheel - self->wheels_));
  }
  ++self->edges_;
  wheel->dueCycles += self->periodCycles_;
  const auto next = static_cast<avr_cycle_count_t>(wheel->dueCycles + 0.5);
  return next > when ? next : when + 1;
}

// Wheel w's B channel is PK<w> here (board pin map), PCINT16 + w in PCMSK2.
void SimavrEncoders::raisePinChange(uint8_t wheel) {
  if (bPort_ == 'K' && (avr_->data[kPcmsk2] & (1U << wheel)) != 0U) {
    avr_raise_interrupt(avr_, &portKPinChange_);
  }
}

}  // namespace pnsim
