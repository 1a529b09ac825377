// apps/robot/sensor_fit.cpp — nominal calibrations of the reference sensor set (the paper names
// pH, free chlorine, turbidity and conductivity; temperature is needed to compensate them).
// Each unit's own offsets belong in EEPROM; these are the data-sheet-typical defaults.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/sensor_fit.hpp"

#include "kernel/progmem.hpp"

namespace robot {
namespace {

// referenceV, offsetV, transimpedanceOhm, zeroSignal, sensitivity, min, max, filterTimeConstantS
const drivers::SensorCalibration kWaterSensors[kWaterSensorCount] PN_PROGMEM = {
    // pH through a x3 buffer: 2.5 V at pH 7, -0.1774 V/pH (3 x -59.16 mV at 25 degC).
    {5.0f, 0.0f, 0.0f, 3.7418f, -0.1774f, 0.0f, 14.0f, 2.0f},
    // Amperometric free chlorine: 50 nA per mg/L through 10 MOhm with a 0.5 V offset.
    {5.0f, 0.5f, 10.0e6f, 0.0f, 50.0e-9f, 0.0f, 5.0f, 5.0f},
    // Optical turbidity: 4.2 V clear water, -3 mV per NTU.
    {5.0f, 0.0f, 0.0f, 4.2f, -0.003f, 0.0f, 1000.0f, 2.0f},
    // Conductivity transmitter, 4..20 mA for 0..2000 uS/cm across a 250 Ohm shunt.
    {5.0f, 0.0f, 250.0f, 0.004f, 8.0e-6f, 0.0f, 2000.0f, 2.0f},
    // Temperature (TMP36 class): 0.5 V at 0 degC, 10 mV per degC.
    {5.0f, 0.0f, 0.0f, 0.5f, 0.01f, -5.0f, 40.0f, 5.0f},
};

const drivers::SensorCalibration kBattery PN_PROGMEM = {5.0f,  0.0f, 0.0f,  0.0f,
                                                        0.25f, 9.0f, 13.0f, 1.0f};

}  // namespace

kernel::FlashString waterSensorName(uint8_t index) {
  switch (static_cast<WaterSensor>(index)) {
    case WaterSensor::Ph:
      return PN_FLASH_STRING("ph");
    case WaterSensor::FreeChlorine:
      return PN_FLASH_STRING("cl_mgl");
    case WaterSensor::Turbidity:
      return PN_FLASH_STRING("turb_ntu");
    case WaterSensor::Conductivity:
      return PN_FLASH_STRING("cond_uscm");
    case WaterSensor::Temperature:
      return PN_FLASH_STRING("temp_c");
  }
  return PN_FLASH_STRING("?");
}

drivers::SensorCalibration waterSensorCalibration(uint8_t index) {
  drivers::SensorCalibration calibration;
  kernel::progmemCopy(&calibration, &kWaterSensors[index < kWaterSensorCount ? index : 0],
                      sizeof calibration);
  return calibration;
}

drivers::SensorCalibration batteryCalibration() {
  drivers::SensorCalibration calibration;
  kernel::progmemCopy(&calibration, &kBattery, sizeof calibration);
  return calibration;
}

float batteryReadingV(const drivers::SensorChannel& battery) {
  switch (battery.status()) {
    case drivers::SensorStatus::Ok:
      return battery.value();
    case drivers::SensorStatus::BelowRange:
    case drivers::SensorStatus::AboveRange:
      return battery.rawValue();
    case drivers::SensorStatus::Saturated:  // the ADC at 0 or full scale: the sense line, not
    case drivers::SensorStatus::NoSample:   // the pack (a pack at 0 V would not run the MCU)
    case drivers::SensorStatus::BadCalibration:
      break;
  }
  return -1.0f;
}

}  // namespace robot
