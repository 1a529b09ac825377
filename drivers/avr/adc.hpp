// drivers/avr/adc.hpp — ATmega2560 ADC: interrupt-driven scan over a channel list with
// oversampling; results are read by a task.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <avr/interrupt.h>
#include <avr/io.h>
#include <stdint.h>

#include "kernel/critical_section.hpp"

namespace avr {

/// REFS1:0 (datasheet "ADMUX"). On the Mega, AVCC is the 5 V rail.
enum class AdcReference : uint8_t { Aref = 0, Avcc = 1, Internal1V1 = 2, Internal2V56 = 3 };

/// Sweeps `ChannelCount` single-ended channels on request. Each channel sums 2^OversampleLog2
/// conversions (a 10-bit count times 2^k: up to k/2 extra bits when the input carries noise),
/// then the sum is published and the next channel starts; after the last one the ADC stops
/// until the next startSweep(). Prescaler 128: 125 kHz ADC clock, 13 clocks = 104 us per
/// conversion, so a sweep of 6 channels x 16 takes 10 ms and 96 interrupts. A sweep per
/// reading instead of a continuous scan: the continuous one cost ~4 % of the CPU in interrupts
/// for values read ten times a second. Route the vector with PN_AVR_ADC_ISR(Type).
template <uint8_t ChannelCount, uint8_t OversampleLog2, AdcReference Reference = AdcReference::Avcc>
class ScanningAdc {
  static_assert(ChannelCount >= 1 && ChannelCount <= 16, "1..16 channels");
  static_assert(OversampleLog2 <= 6, "at most 64 conversions per result (16-bit sum)");

 public:
  static constexpr uint8_t kSamplesPerResult = 1U << OversampleLog2;
  /// Largest published value: 1023 * 2^k.
  static constexpr uint16_t kFullScale = 1023U * kSamplesPerResult;

  /// `channels[i]` is the ADC channel (0..15) scanned as entry i. Disables the digital input
  /// buffers of those pins and enables the ADC; nothing is converted before startSweep().
  static void initialize(const uint8_t (&channels)[ChannelCount]) {
    for (uint8_t i = 0; i < ChannelCount; ++i) {
      channels_[i] = channels[i] & 0x0F;
      if (channels_[i] < 8) {
        DIDR0 |= _BV(channels_[i]);
      } else {
        DIDR2 |= _BV(channels_[i] - 8);
      }
    }
    ADCSRA = _BV(ADEN) | _BV(ADIE) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0);
  }

  /// Starts a sweep over all channels unless one is running. Task context.
  static void startSweep() {
    if (isSweeping_) {
      return;
    }
    isSweeping_ = true;
    accumulator_ = 0;
    samples_ = 0;
    select(0);
    ADCSRA |= _BV(ADSC);
  }
  static bool isSweeping() { return isSweeping_; }

  /// Latest oversampled sum of entry `index` (0..kFullScale), and how many sweeps have
  /// completed (tells a stale value from a fresh one). Task context.
  static uint16_t result(uint8_t index) {
    kernel::CriticalSection lock;
    return results_[index];
  }
  static uint16_t sweeps() {
    kernel::CriticalSection lock;
    return sweeps_;
  }

  /// ADC-complete ISR body.
  __attribute__((always_inline)) static void onConversionIsr() {
    accumulator_ = static_cast<uint16_t>(accumulator_ + ADC);
    if (++samples_ < kSamplesPerResult) {
      ADCSRA |= _BV(ADSC);
      return;
    }
    results_[current_] = accumulator_;
    accumulator_ = 0;
    samples_ = 0;
    const uint8_t next = static_cast<uint8_t>(current_ + 1);
    if (next == ChannelCount) {
      sweeps_ = static_cast<uint16_t>(sweeps_ + 1);
      isSweeping_ = false;
      return;
    }
    select(next);
    // The first conversion after a channel change may still carry the old channel's charge;
    // it is part of the sum here, a known and small error at 104 us per conversion.
    ADCSRA |= _BV(ADSC);
  }

 private:
  static void select(uint8_t index) {
    current_ = index;
    const uint8_t channel = channels_[index];
    ADMUX = static_cast<uint8_t>((static_cast<uint8_t>(Reference) << REFS0) | (channel & 0x07));
    if (channel >= 8) {
      ADCSRB |= _BV(MUX5);
    } else {
      ADCSRB &= static_cast<uint8_t>(~_BV(MUX5));
    }
  }

  static uint8_t channels_[ChannelCount];
  static volatile uint16_t results_[ChannelCount];
  static volatile uint16_t sweeps_;
  static uint16_t accumulator_;
  static uint8_t samples_;
  static uint8_t current_;
  static volatile bool isSweeping_;
};

template <uint8_t C, uint8_t K, AdcReference R>
uint8_t ScanningAdc<C, K, R>::channels_[C];
template <uint8_t C, uint8_t K, AdcReference R>
volatile uint16_t ScanningAdc<C, K, R>::results_[C];
template <uint8_t C, uint8_t K, AdcReference R>
volatile uint16_t ScanningAdc<C, K, R>::sweeps_;
template <uint8_t C, uint8_t K, AdcReference R>
uint16_t ScanningAdc<C, K, R>::accumulator_;
template <uint8_t C, uint8_t K, AdcReference R>
uint8_t ScanningAdc<C, K, R>::samples_;
template <uint8_t C, uint8_t K, AdcReference R>
uint8_t ScanningAdc<C, K, R>::current_;
template <uint8_t C, uint8_t K, AdcReference R>
volatile bool ScanningAdc<C, K, R>::isSweeping_;

}  // namespace avr

/// Routes the ADC-complete vector to the ScanningAdc type `AdcType`.
#define PN_AVR_ADC_ISR(AdcType) \
  ISR(ADC_vect) { AdcType::onConversionIsr(); }
