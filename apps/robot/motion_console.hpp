// apps/robot/motion_console.hpp — the robot's console commands: motion commands typed or fed on
// the bench (the same robot::MotionCommand the rig's ControlCommand frames set), with a one-line
// reply to each.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "apps/common/text_buffer.hpp"
#include "apps/robot/control/motion_command.hpp"
#include "apps/robot/motion_command_frame.hpp"

namespace robot {

/// Runs one console line (split in place):
///   motion track <m/s>                 phase 1 at the speed, -1.5..1.5 m/s
///   motion hold                        phase 2
///   motion idle                        motors off
///   motion turn <angleDeg> <azimuthDeg> <diameterMm> <radiusD>
///                                      angle 0..180, azimuth -180..180, the fitting's pipe
///                                      diameter and centreline radius in diameters (the
///                                      ranges of motion_command_frame.hpp)
///   motion                             the command in force
/// True when a new command was taken: `command` (and for a turn `geometry`) is replaced and the
/// reply is "ok motion phase=N ..." (a bare `motion` replies the same and returns false);
/// otherwise both are unchanged and the reply is "error: ..." naming what was wrong.
bool runConsoleCommand(char* line, MotionCommand& command, TurnGeometry& geometry,
                       common::TextBuffer& reply);

}  // namespace robot
