// drivers/motor/dc_motor.cpp — target clamp and slew limit (the bridge map is inline in
// dc_motor.hpp). SPDX-License-Identifier: Apache-2.0
#include "drivers/motor/dc_motor.hpp"

namespace drivers {

void MotorCommand::setTarget(int16_t dutyPermille) {
  if (dutyPermille > kFullScalePermille) {
    dutyPermille = kFullScalePermille;
  } else if (dutyPermille < -kFullScalePermille) {
    dutyPermille = -kFullScalePermille;
  }
  target_ = dutyPermille;
}

// In 16 bits (it runs for every motor of every control step): |error| <= 2000 and a step is
// limited only below a full swing, so every value fits an int16_t.
void MotorCommand::advance(uint16_t elapsedMs) {
  if (elapsedMs >= fullSwingMs_) {
    output_ = target_;
    return;
  }
  const int16_t maxStep = static_cast<int16_t>(slewPermillePerMs_ * elapsedMs);
  const int16_t error = static_cast<int16_t>(target_ - output_);
  if (error > maxStep) {
    output_ = static_cast<int16_t>(output_ + maxStep);
  } else if (error < -maxStep) {
    output_ = static_cast<int16_t>(output_ - maxStep);
  } else {
    output_ = target_;
  }
}

void MotorCommand::stop() {
  target_ = 0;
  output_ = 0;
}

}  // namespace drivers
