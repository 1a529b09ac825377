// apps/robot/sensor_fit.hpp — the robot's water-quality sensors and battery sense as data: which
// analytes, their names and units, and their nominal calibrations (sensor_fit.cpp).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "drivers/analog/sensor_channel.hpp"
#include "kernel/progmem.hpp"

namespace robot {

/// The five water-quality channels, in ADC scan order (the board maps them to ADC pins).
enum class WaterSensor : uint8_t { Ph, FreeChlorine, Turbidity, Conductivity, Temperature };
constexpr uint8_t kWaterSensorCount = 5;

/// Short name for reports ("ph", "cl_mgl", ...), unit included where there is one.
kernel::FlashString waterSensorName(uint8_t index);

/// Nominal calibration of water sensor `index` (copied out of flash).
drivers::SensorCalibration waterSensorCalibration(uint8_t index);

/// Battery sense: the pack through a 30 k / 10 k divider; valid 9.0..13.0 V (a 3S Li-ion pack
/// from empty to full), so BelowRange is the low-battery signal.
drivers::SensorCalibration batteryCalibration();

/// The battery channel's reading for the controller's low-battery failsafe
/// (ControlInputs::batteryReadingV), V: the filtered value when Ok; the latest sample when it
/// is out of the valid range; -1 (no reading) before the first sample, with a bad calibration
/// or with the ADC saturated (at 0 it is the sense line that is open: a pack at 0 V would not
/// run the MCU; simavr's ADC reads 0 too).
float batteryReadingV(const drivers::SensorChannel& battery);

}  // namespace robot
