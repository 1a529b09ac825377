// drivers/motor/dc_motor.hpp — DC gear motor behind an H-bridge (VNH5019 class): signed duty,
// direction and brake pins, slew limit, and a shared enable that is the failsafe.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace drivers {

/// Bridge inputs for one motor (VNH5019 truth table: INA=1/INB=0 forward, 0/1 reverse,
/// 0/0 brake to ground).
struct BridgeOutput {
  bool inA;
  bool inB;
  uint16_t pwmCounts;  ///< 0..TOP of the PWM channel
};

/// The motor command path without I/O: limits the rate of change of the duty and maps a signed
/// duty to bridge inputs.
class MotorCommand {
 public:
  static constexpr int16_t kFullScalePermille = 1000;
  /// The largest change a target can ask for: full reverse to full forward.
  static constexpr uint16_t kFullSwingPermille = 2U * kFullScalePermille;

  /// @param slewPermillePerMs largest duty change per millisecond (> 0); limits current
  ///        spikes and gear shocks on reversal.
  explicit MotorCommand(uint16_t slewPermillePerMs)
      : slewPermillePerMs_(slewPermillePerMs),
        fullSwingMs_(slewPermillePerMs == 0
                         ? UINT16_MAX
                         : static_cast<uint16_t>((kFullSwingPermille + slewPermillePerMs - 1U) /
                                                 slewPermillePerMs)) {}

  /// Sets the wanted duty in permille of full voltage, clamped to -1000..1000 (+ = forward).
  void setTarget(int16_t dutyPermille);
  /// Moves the output towards the target by at most the slew limit for `elapsedMs`.
  void advance(uint16_t elapsedMs);
  /// Sets target and output to 0 at once (no slew): the failsafe path.
  void stop();

  int16_t targetPermille() const { return target_; }
  int16_t outputPermille() const { return output_; }
  /// Bridge inputs for the present output on a PWM channel with `top` counts; 0 = brake.
  BridgeOutput bridge(uint16_t top) const;

 private:
  uint16_t slewPermillePerMs_;
  // Elapsed time from which the slew limit allows a full swing: advance() stays in 16 bits.
  uint16_t fullSwingMs_;
  int16_t target_ = 0;
  int16_t output_ = 0;
};

// Inline: every DcMotor passes its channel's constant TOP, so the scale's halves fold at compile
// time.
inline BridgeOutput MotorCommand::bridge(uint16_t top) const {
  BridgeOutput out;
  const uint16_t magnitude = static_cast<uint16_t>(output_ < 0 ? -output_ : output_);
  // magnitude * top / 1000 without a 32-bit division (~600 cycles on the AVR): 4195 / 2^22 is
  // 1/1000 to 1.6e-4 relative, so the result is at most one count above the exact quotient
  // (checked for every duty and TOP up to 1023 in dc_motor_test.cpp). Computed exactly as
  // (magnitude * scale) >> 22 with scale = top * 4195 split into its 16-bit halves: two 16-bit
  // multiplies, where one 32-bit multiply and a 22-pass shift loop took ~290 cycles.
  const uint32_t scale = static_cast<uint32_t>(top) * 4195UL;  // < 2^22
  const uint16_t scaleHigh = static_cast<uint16_t>(scale >> 16);
  const uint16_t scaleLow = static_cast<uint16_t>(scale);
  const uint16_t lowPart =
      static_cast<uint16_t>((static_cast<uint32_t>(magnitude) * scaleLow) >> 16);
  out.pwmCounts = static_cast<uint16_t>((magnitude * scaleHigh + lowPart) >> 6);
  out.inA = output_ > 0;
  out.inB = output_ < 0;
  return out;
}

/// One motor on a PWM channel and two direction pins.
/// @tparam Pwm  static connect(), setDuty(counts), kTop (avr::TimerPwmChannel or a host fake)
/// @tparam InA, InB pin types
template <typename Pwm, typename InA, typename InB>
class DcMotor {
 public:
  explicit DcMotor(uint16_t slewPermillePerMs) : command_(slewPermillePerMs) {}

  /// Pins to outputs, braked, duty 0, PWM connected.
  void initialize() {
    InA::reset();
    InB::reset();
    InA::setOutput();
    InB::setOutput();
    Pwm::setDuty(0);
    Pwm::connect();
  }
  void setTarget(int16_t dutyPermille) { command_.setTarget(dutyPermille); }
  /// Applies the slew-limited command; call from the motor task every `elapsedMs`.
  void update(uint16_t elapsedMs) {
    command_.advance(elapsedMs);
    apply();
  }
  /// Duty 0 and brake immediately.
  void stop() {
    command_.stop();
    apply();
  }
  const MotorCommand& command() const { return command_; }

 private:
  void apply() {
    const BridgeOutput out = command_.bridge(Pwm::kTop);
    Pwm::setDuty(out.pwmCounts);
    InA::set(out.inA);
    InB::set(out.inB);
  }
  MotorCommand command_;
};

/// The bridges' shared enable line: the failsafe. Disarmed from reset on; arm() only after the
/// motors have been initialised and commanded to zero.
template <typename EnablePin>
class MotorEnable {
 public:
  static void initialize() {
    EnablePin::reset();
    EnablePin::setOutput();
  }
  static void arm() { EnablePin::set(); }
  /// Cuts all bridges at once, whatever the PWM does. ISR-safe (one pin write).
  static void failsafe() { EnablePin::reset(); }
  static bool isArmed() { return EnablePin::read(); }
};

}  // namespace drivers
