// apps/robot/motion_command_frame.cpp — ControlCommand frame to MotionCommand and turn geometry.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/motion_command_frame.hpp"

namespace robot {

bool takeControlCommandFrame(const hil::protocol::ControlCommand& frame, MotionCommand& command,
                             TurnGeometry& geometry) {
  const uint16_t diameterMm = frame.pipeDiameterMm;
  const uint8_t radiusEighths = frame.turnRadiusEighthD;
  const bool isTurn = frame.phase == static_cast<uint8_t>(MotionPhase::Turn);
  const uint16_t speedMmps =
      static_cast<uint16_t>(frame.speedMmps < 0 ? -frame.speedMmps : frame.speedMmps);
  if ((isTurn && speedMmps != 0 &&
       (speedMmps < kMinTurnSpeedMmps || speedMmps > kMaxTurnSpeedMmps)) ||
      (isTurn && (diameterMm == 0 || radiusEighths == 0)) ||
      (diameterMm != 0 && (diameterMm < kMinPipeDiameterMm || diameterMm > kMaxPipeDiameterMm)) ||
      (radiusEighths != 0 &&
       (radiusEighths < kMinTurnRadiusEighthD || radiusEighths > kMaxTurnRadiusEighthD))) {
    return false;
  }
  if (diameterMm != 0) {
    geometry.pipeDiameterM = static_cast<float>(diameterMm) * 0.001f;
  }
  if (radiusEighths != 0) {
    geometry.turnRadiusDiameters = static_cast<float>(radiusEighths) * 0.125f;
  }
  constexpr float kRadPerDeg = 3.14159265f / 180.0f;
  command.phase = static_cast<MotionPhase>(frame.phase);
  command.speedMps = static_cast<float>(frame.speedMmps) * 0.001f;
  command.turnAngleRad = static_cast<float>(frame.turnAngleDeg) * kRadPerDeg;
  command.turnAzimuthRad = static_cast<float>(frame.turnAzimuthDeg) * kRadPerDeg;
  return true;
}

}  // namespace robot
