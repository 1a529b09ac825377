// tests/unit/apps/robot/motion_command_frame_test.cpp — the robot's take of a ControlCommand
// frame: units, the geometry kept when a field is 0, impossible geometry and turn speeds refused.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/motion_command_frame.hpp"

#include <gtest/gtest.h>

namespace robot {
namespace {

hil::protocol::ControlCommand turnFrame(uint16_t diameterMm, uint8_t radiusEighths) {
  hil::protocol::ControlCommand frame = {};
  frame.phase = 3;
  frame.speedMmps = -150;
  frame.turnAngleDeg = 90;
  frame.turnAzimuthDeg = -90;
  frame.pipeDiameterMm = diameterMm;
  frame.turnRadiusEighthD = radiusEighths;
  return frame;
}

TEST(MotionCommandFrameTest, ConvertsUnitsAndSetsTheFittingGeometry) {
  MotionCommand command = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  TurnGeometry geometry = kBootTurnGeometry;
  ASSERT_TRUE(takeControlCommandFrame(turnFrame(229, 6), command, geometry));  // 9-in tee branch
  EXPECT_EQ(command.phase, MotionPhase::Turn);
  EXPECT_FLOAT_EQ(command.speedMps, -0.15f);
  EXPECT_NEAR(command.turnAngleRad, 1.5707963f, 1e-6f);
  EXPECT_NEAR(command.turnAzimuthRad, -1.5707963f, 1e-6f);
  EXPECT_FLOAT_EQ(geometry.pipeDiameterM, 0.229f);
  EXPECT_FLOAT_EQ(geometry.turnRadiusDiameters, 0.75f);
  EXPECT_FLOAT_EQ(geometry.contactRadiusM(), 0.1145f);
  EXPECT_FLOAT_EQ(geometry.turnRadiusM(), 0.17175f);
}

TEST(MotionCommandFrameTest, AZeroFieldKeepsTheGeometryInForce) {
  MotionCommand command = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  TurnGeometry geometry = kBootTurnGeometry;
  hil::protocol::ControlCommand track = {};
  track.phase = 1;
  track.speedMmps = 200;
  ASSERT_TRUE(takeControlCommandFrame(track, command, geometry));
  EXPECT_EQ(command.phase, MotionPhase::TrackSpeed);
  EXPECT_FLOAT_EQ(command.speedMps, 0.2f);
  EXPECT_FLOAT_EQ(geometry.pipeDiameterM, kBootTurnGeometry.pipeDiameterM);
  EXPECT_FLOAT_EQ(geometry.turnRadiusDiameters, kBootTurnGeometry.turnRadiusDiameters);
  hil::protocol::ControlCommand hold = {};
  hold.phase = 2;
  hold.pipeDiameterMm = 559;  // the pipe the robot is in now, without a fitting
  ASSERT_TRUE(takeControlCommandFrame(hold, command, geometry));
  EXPECT_FLOAT_EQ(geometry.pipeDiameterM, 0.559f);
  EXPECT_FLOAT_EQ(geometry.turnRadiusDiameters, 1.5f) << "the radius in D stays";
}

// A turn's speed: 0 takes the controller's default; 50..300 mm/s either way; else refused.
TEST(MotionCommandFrameTest, ATurnSpeedOutsideTheTurnRangeRefusesTheCommand) {
  MotionCommand command = {MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  TurnGeometry geometry = kBootTurnGeometry;
  for (const int16_t speedMmps : {0, 50, -50, 300, -300}) {
    hil::protocol::ControlCommand frame = turnFrame(356, 12);
    frame.speedMmps = speedMmps;
    EXPECT_TRUE(takeControlCommandFrame(frame, command, geometry)) << speedMmps;
    EXPECT_FLOAT_EQ(command.speedMps, speedMmps * 0.001f);
  }
  for (const int16_t speedMmps : {1, 49, -49, 301, -301, 1500}) {
    hil::protocol::ControlCommand frame = turnFrame(356, 12);
    frame.speedMmps = speedMmps;
    command.speedMps = 0.123f;
    EXPECT_FALSE(takeControlCommandFrame(frame, command, geometry)) << speedMmps;
    EXPECT_FLOAT_EQ(command.speedMps, 0.123f) << "left as it was";
  }
  hil::protocol::ControlCommand track = {};
  track.phase = 1;
  track.speedMmps = 1500;  // the range is a turn's only
  EXPECT_TRUE(takeControlCommandFrame(track, command, geometry));
}

// An impossible geometry, or a turn without its fitting's, refuses the whole command.
TEST(MotionCommandFrameTest, AnImpossibleGeometryRefusesTheWholeCommand) {
  MotionCommand command = {MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  TurnGeometry geometry = kBootTurnGeometry;
  for (const hil::protocol::ControlCommand& bad :
       {turnFrame(199, 12), turnFrame(601, 12), turnFrame(1023, 12), turnFrame(1, 12),
        turnFrame(356, 3), turnFrame(356, 1), turnFrame(0, 12), turnFrame(356, 0),
        turnFrame(0, 0)}) {
    EXPECT_FALSE(takeControlCommandFrame(bad, command, geometry))
        << bad.pipeDiameterMm << " mm, " << int{bad.turnRadiusEighthD} << "/8 D";
    EXPECT_EQ(command.phase, MotionPhase::TrackSpeed) << "the previous command stays";
    EXPECT_FLOAT_EQ(command.speedMps, 0.3f);
    EXPECT_FLOAT_EQ(geometry.pipeDiameterM, kBootTurnGeometry.pipeDiameterM);
    EXPECT_FLOAT_EQ(geometry.turnRadiusDiameters, kBootTurnGeometry.turnRadiusDiameters);
  }
  EXPECT_TRUE(takeControlCommandFrame(turnFrame(kMinPipeDiameterMm, kMinTurnRadiusEighthD), command,
                                      geometry));
  EXPECT_TRUE(takeControlCommandFrame(turnFrame(kMaxPipeDiameterMm, 63), command, geometry));
}

}  // namespace
}  // namespace robot
