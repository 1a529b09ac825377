// tests/unit/apps/robot/motion_console_test.cpp — the robot's console motion commands: each
// command and its reply, and every malformed line rejected with the command left in force.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/motion_console.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

struct Outcome {
  std::string reply;
  robot::MotionCommand command;
  robot::TurnGeometry geometry;
  bool taken;  // runConsoleCommand said a new command was taken
};

// The line as the console service hands it over: a writable copy.
Outcome runLine(const std::string& text,
                robot::MotionCommand start = {robot::MotionPhase::Idle, 0.0f, 0.0f, 0.0f}) {
  std::string line = text;
  char storage[161];
  common::TextBuffer reply(storage, sizeof storage);
  robot::TurnGeometry geometry = robot::kBootTurnGeometry;
  const bool taken = robot::runConsoleCommand(&line[0], start, geometry, reply);
  EXPECT_FALSE(reply.hasOverflowed()) << text;
  return {reply.text(), start, geometry, taken};
}

TEST(MotionConsoleTest, TrackSetsPhaseOneAndTheSpeed) {
  const Outcome o = runLine("motion track 0.2");
  EXPECT_EQ(o.reply, "ok motion phase=1 speed_mps=0.200");
  EXPECT_EQ(o.command.phase, robot::MotionPhase::TrackSpeed);
  EXPECT_FLOAT_EQ(o.command.speedMps, 0.2f);
  EXPECT_TRUE(o.taken);
  EXPECT_EQ(runLine("motion track -1.5").reply, "ok motion phase=1 speed_mps=-1.500");
}

TEST(MotionConsoleTest, HoldIdleAndTurn) {
  const robot::MotionCommand tracking = {robot::MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  const Outcome hold = runLine("motion hold", tracking);
  EXPECT_EQ(hold.reply, "ok motion phase=2");
  EXPECT_EQ(hold.command.phase, robot::MotionPhase::HoldStill);
  EXPECT_EQ(hold.command.speedMps, 0.0f);
  const Outcome idle = runLine("motion idle", tracking);
  EXPECT_EQ(idle.reply, "ok motion phase=0");
  EXPECT_EQ(idle.command.phase, robot::MotionPhase::Idle);
  const Outcome turn = runLine("motion turn 90 -45 229 0.75");
  EXPECT_EQ(turn.reply,
            "ok motion phase=3 angle_deg=90.0 azimuth_deg=-45.0 diameter_mm=229 radius_d=0.750");
  EXPECT_EQ(turn.command.phase, robot::MotionPhase::Turn);
  EXPECT_NEAR(turn.command.turnAngleRad, 1.5707963f, 1e-6f);
  EXPECT_NEAR(turn.command.turnAzimuthRad, -0.7853982f, 1e-6f);
  EXPECT_FLOAT_EQ(turn.geometry.pipeDiameterM, 0.229f);
  EXPECT_FLOAT_EQ(turn.geometry.turnRadiusDiameters, 0.75f);
  const Outcome query = runLine("motion", tracking);
  EXPECT_EQ(query.reply, "ok motion phase=1 speed_mps=0.300")
      << "a bare 'motion' reports the command in force";
  EXPECT_FALSE(query.taken) << "and is not a new command";
}

TEST(MotionConsoleTest, MalformedLinesAreRejectedAndLeaveTheCommandInForce) {
  const robot::MotionCommand tracking = {robot::MotionPhase::TrackSpeed, 0.3f, 0.0f, 0.0f};
  const struct {
    const char* line;
    const char* reply;
  } cases[] = {
      {"stop", "error: unknown command 'stop' (commands: motion track|hold|idle|turn)"},
      {"motion fly", "error: unknown motion command 'fly' (track|hold|idle|turn)"},
      {"motion track", "error: usage: motion track <m/s>"},
      {"motion track 0.2 0.3", "error: usage: motion track <m/s>"},
      {"motion track fast", "error: speed 'fast' is not a number"},
      {"motion track 1.6", "error: speed 1.6 is outside -1.5..1.5"},
      {"motion track -2", "error: speed -2 is outside -1.5..1.5"},
      {"motion hold now", "error: usage: motion hold"},
      {"motion idle 1", "error: usage: motion idle"},
      {"motion turn 90",
       "error: usage: motion turn <angleDeg> <azimuthDeg> <diameterMm> <radiusD>"},
      {"motion turn 90 -90",
       "error: usage: motion turn <angleDeg> <azimuthDeg> <diameterMm> <radiusD>"},
      {"motion turn 200 0 356 1.5", "error: angle 200 is outside 0.0..180.0"},
      {"motion turn 90 181 356 1.5", "error: azimuth 181 is outside -180.0..180.0"},
      {"motion turn 90 left 356 1.5", "error: azimuth 'left' is not a number"},
      {"motion turn 90 0 150 1.5", "error: diameter 150 is outside 200.0..600.0"},
      {"motion turn 90 0 356 0.25", "error: radius 0.25 is outside 0.5..7.9"},
      {"motion turn 1 2 3 4 5 6",
       "error: usage: motion turn <angleDeg> <azimuthDeg> <diameterMm> <radiusD>"},
      {"MOTION idle", "error: unknown command 'MOTION' (commands: motion track|hold|idle|turn)"},
  };
  for (const auto& c : cases) {
    const Outcome o = runLine(c.line, tracking);
    EXPECT_EQ(o.reply, c.reply) << c.line;
    EXPECT_EQ(o.command.phase, robot::MotionPhase::TrackSpeed) << c.line;
    EXPECT_EQ(o.command.speedMps, 0.3f) << c.line;
    EXPECT_EQ(o.geometry.pipeDiameterM, robot::kBootTurnGeometry.pipeDiameterM) << c.line;
    EXPECT_FALSE(o.taken) << c.line;
  }
}

}  // namespace
