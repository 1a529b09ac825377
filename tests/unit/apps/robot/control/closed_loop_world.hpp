// tests/unit/apps/robot/control/closed_loop_world.hpp — what the host runs of the motion
// controller against hil/sim's World share: a straight 14-in pipe scenario with a start tilt, and
// the world's raw sensor readings turned into ControlInputs as the firmware's drivers do
// (drivers/mpu6050 toSi at AFS_SEL 0 / FS_SEL 0, drivers::EncoderSpeeds, the battery divider).
// Used by closed_loop_test.cpp and tests/target/host/control_trace_recorder.cpp.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/robot/control/motion_controller.hpp"
#include "drivers/encoder/quadrature.hpp"
#include "hil/sim/world.hpp"

namespace robot {
namespace closedloop {

/// Scenario text: a 20-m straight 14-in pipe, the robot 0.2 m in, rolled `rollDeg`, tilted
/// `phiDeg`/`psiDeg`; `filled` water or dry.
inline std::string straightPipe(double phiDeg, double psiDeg, int rollDeg, bool filled) {
  return "name: straight\n"
         "robot: {startOffsetM: 0.2, rollDeg: " +
         std::to_string(rollDeg) + ", phiDeg: " + std::to_string(phiDeg) +
         ", psiDeg: " + std::to_string(psiDeg) +
         "}\n"
         "network:\n"
         "  fittings:\n"
         "    - {id: launch, type: end}\n"
         "    - {id: cap, type: end}\n"
         "  segments:\n"
         "    - {id: s1, from: launch, to: cap, lengthM: 20.0, diameterIn: 14, filled: " +
         std::string(filled ? "true" : "false") +
         "}\n"
         "route: {start: launch, segments: [s1]}\n";
}

/// The firmware's conversions of the world's readings: one call per 5 ms control period.
class WorldSensors {
 public:
  /// Fills the IMU (always fresh), wheel-speed and battery fields of `in` at period `k`.
  void read(hil::sim::World& world, int k, ControlInputs& in) {
    const uint32_t nowUs = static_cast<uint32_t>(k) * 5000U;
    const hil::sim::ImuSample imu = world.readImu();
    for (std::size_t i = 0; i < 3; ++i) {
      in.accelMps2[i] = static_cast<float>(imu.accelLsb[i]) * kAccelPerLsb;
      in.gyroRadPerS[i] = static_cast<float>(imu.gyroLsb[i]) * kGyroPerLsb;
    }
    in.imuFresh = true;
    const hil::sim::EncoderSample enc = world.readEncoders();
    const int32_t counts[3] = {enc.counts[0], enc.counts[1], enc.counts[2]};
    encoders_.update(counts, nowUs, in.wheelRadPerS);
    in.batteryV = static_cast<float>(world.readBatteryAdc()) * 5.0f / 1024.0f / 0.25f;
  }

 private:
  static constexpr float kAccelPerLsb = 2.0f * 9.80665f / 32768.0f;
  static constexpr float kGyroPerLsb = 250.0f * 3.14159265f / 180.0f / 32768.0f;
  drivers::EncoderSpeeds<3> encoders_{1216.0f, 1.0e6f};  // over the microsecond clock above
};

}  // namespace closedloop
}  // namespace robot
