// apps/robot/motion_command_frame.hpp — a ControlCommand frame (drivers/link) turned into the
// controller's MotionCommand and the turn geometry in force, with the plausibility check that
// keeps an impossible fitting away from the turn generator.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/control/motion_command.hpp"
#include "link/frames.hpp"

namespace robot {

/// The fitting geometry the turn generator works with (MotionController::setTurnGeometry).
struct TurnGeometry {
  float pipeDiameterM;        ///< inner diameter of the pipe at the fitting
  float turnRadiusDiameters;  ///< the fitting's centreline radius in pipe diameters

  float contactRadiusM() const { return 0.5f * pipeDiameterM; }
  float turnRadiusM() const { return turnRadiusDiameters * pipeDiameterM; }
};

/// Until a command gives its fitting's: the seed paper's 14-in test pipe, a long bend (1.5 D).
constexpr TurnGeometry kBootTurnGeometry = {0.3556f, 1.5f};

/// What the robot's arms span (9-22 in is 229-559 mm) with a margin, mm. A diameter outside
/// cannot be the pipe the robot is in.
constexpr uint16_t kMinPipeDiameterMm = 200;
constexpr uint16_t kMaxPipeDiameterMm = 600;
/// A centreline tighter than half a diameter is not a fitting the body can pass (a tee branch
/// is 0.75 D), eighths of a diameter; the frame's 6 bits end at 63/8 D.
constexpr uint8_t kMinTurnRadiusEighthD = 4;
constexpr uint8_t kMaxTurnRadiusEighthD = 63;

/// A turn's own speed, |mm/s| (0: the controller's default, MotionControllerConfig::
/// turnSpeedMps): below 50 mm/s the turn's time bound grows past a minute; above 300 mm/s the
/// turn rate in a 9-in tee branch (R = 0.17 m) passes 100 deg/s and the wheels' differential
/// 7 rad/s, beyond what the turn generator was tried at (docs/control.md, "Turn speed").
constexpr uint16_t kMinTurnSpeedMmps = 50;
constexpr uint16_t kMaxTurnSpeedMmps = 300;

/// Takes `frame` into `command` and `geometry`. A geometry field of 0 keeps the value in force,
/// except in a turn, which must carry its fitting's (never the previous fitting's by accident).
/// False, and both left as they were, when a turn lacks its geometry, a geometry field is
/// outside the ranges above, or a turn's speed is neither 0 nor within the turn speed range:
/// the previous command stays in force (the caller counts it).
bool takeControlCommandFrame(const hil::protocol::ControlCommand& frame, MotionCommand& command,
                             TurnGeometry& geometry);

}  // namespace robot
