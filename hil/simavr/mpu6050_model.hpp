// hil/simavr/mpu6050_model.hpp — an MPU-6050 on the simulated ATmega2560's TWI bus and a pin for
// its data-ready INT: pipenav's register-level fake chip (drivers/host) behind simavr's TWI IRQ
// messages, sampling at the rate its registers select.
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <stdint.h>

#include "drivers/host/mpu6050_fake.hpp"

extern "C" {
#include <simavr/sim_avr.h>
#include <simavr/sim_interrupts.h>
}

namespace pnsim {

/// The chip at rest and level (z up: 0, 0, +1 g), small constant rates, a few LSB of noise (a
/// real chip never repeats a burst, and the driver reports identical bursts as stuck).
class SimavrMpu6050 {
 public:
  /// Connects to TWI 0 at the 7-bit `address` and drives pin `intPin` of port `intPort` ('B')
  /// with the INT line. Call once, after avr_init() and before the run. `clockErrorPpm` is the
  /// chip's sample clock against its nominal rate: the chip runs on its own oscillator, so on a
  /// real board the samples drift against the AVR's ticks; at 0 their phase is frozen at boot.
  void attach(avr_t* avr, uint8_t address, char intPort, uint8_t intPin,
              double clockErrorPpm = 0.0);

  host::Mpu6050Fake& chip() { return chip_; }
  uint32_t samples() const { return chip_.samplesProduced(); }
  uint32_t transactions() const { return chip_.addressedCount(); }

 private:
  static void onMasterMessage(avr_irq_t* irq, uint32_t value, void* param);
  static avr_cycle_count_t onSampleClock(avr_t* avr, avr_cycle_count_t when, void* param);

  host::Mpu6050Fake chip_;
  avr_t* avr_ = nullptr;
  avr_irq_t* toMaster_ = nullptr;  // our end of TWI_IRQ_INPUT
  avr_irq_t* intPin_ = nullptr;
  uint8_t address_ = 0;
  bool isSelected_ = false;
  double clockScale_ = 1.0;     // sample period / nominal
  double nextSampleCycle_ = 0;  // exact due time of the next sample clock
};

/// Quadrature signals on the three encoders' pins at a constant edge rate per wheel.
class SimavrEncoders {
 public:
  struct Channel {
    char port;
    uint8_t pin;
  };
  /// `edgesPerSecond` per wheel (both edges of both channels; negative: backwards, B leads A);
  /// the wheels' edges are staggered by a third of an edge period so that they do not coincide.
  /// simavr 1.6's ATmega2560 has no pin-change interrupt on port K (PCINT16..23): when the B
  /// channels are there, this raises PCINT2 itself, as PCICR and PCMSK2 enable it.
  void attach(avr_t* avr, const Channel (&pins)[3][2], double edgesPerSecond, double fromS);
  uint64_t edges() const { return edges_; }

 private:
  struct Wheel {
    SimavrEncoders* owner;
    avr_irq_t* a;
    avr_irq_t* b;
    uint8_t position;  // 0..3 on the forward cycle 00, 10, 11, 01
    double dueCycles;  // exact due time of the next edge
  };
  static avr_cycle_count_t onEdge(avr_t* avr, avr_cycle_count_t when, void* param);
  void raisePinChange(uint8_t pin);

  avr_t* avr_ = nullptr;
  Wheel wheels_[3] = {};
  char bPort_ = 0;
  avr_int_vector_t portKPinChange_ = {};
  double periodCycles_ = 0.0;
  bool isForward_ = true;
  uint64_t edges_ = 0;
};

}  // namespace pnsim
