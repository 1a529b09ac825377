// tests/unit/hil/sim/scenario_test.cpp — scenario and parameter loading: the shipped scenarios,
// route legs and layout, mission map derivation, the control schedule, and errors naming file,
// line and field.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace hil::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SimScenarioTest, ParameterFileDerivesTheCalibrations) {
  const RobotParams p = test::defaultParams();
  EXPECT_DOUBLE_EQ(p.physicsStepS, 0.001);
  EXPECT_NEAR(p.flow.dragCoefficient, 26.1 / (0.5 * 998.0 * 0.03 * 1.44), 1e-12);
  EXPECT_NEAR(p.radio.waterExponent, 16.0 / (10.0 * std::log10(13.0 / 3.0)), 1e-12);
  EXPECT_GT(p.radio.perWidthDb, 0.5);
  EXPECT_LT(p.radio.perWidthDb, 1.5);
  EXPECT_NEAR(p.contact.radialStiffnessNPerM(), 3350.0 * 0.736 * 0.736, 1e-9);
}

TEST(SimScenarioTest, StraightScenarioHasOneSegmentAndOneRelayAtTheCap) {
  const Scenario sc = test::loadOrFail(test::scenarioPath("straight.yaml"));
  ASSERT_EQ(sc.network.legs().size(), 1U);
  EXPECT_DOUBLE_EQ(sc.network.routeLengthM(), 20.0);
  EXPECT_NEAR(sc.network.legs()[0].diameterM, 14 * 0.0254, 1e-12);
  EXPECT_DOUBLE_EQ(sc.network.legs()[0].flowAlongMps, -0.3);
  ASSERT_EQ(sc.network.missionMap().size(), 1U);
  EXPECT_EQ(sc.network.missionMap()[0].rna, 1);
  EXPECT_EQ(sc.network.missionMap()[0].configuration, ConfigurationType::End);
  EXPECT_EQ(sc.seed, 1U);
}

TEST(SimScenarioTest, SingleJunctionIsTheSeedExperimentWithRnaArrayOfOne) {
  const Scenario sc = test::loadOrFail(test::scenarioPath("single-junction.yaml"));
  ASSERT_EQ(sc.network.missionMap().size(), 1U);
  EXPECT_EQ(sc.network.missionMap()[0].rna, 1);
  EXPECT_EQ(sc.network.missionMap()[0].configuration, ConfigurationType::TeeBranch);
  EXPECT_DOUBLE_EQ(sc.network.missionMap()[0].routeDistanceM, 3.0);
  EXPECT_FALSE(sc.network.legs()[0].filled) << "the bench pipe was dry";
  EXPECT_NEAR(sc.start.psiRad, 14.0 * kPi / 180.0, 1e-12) << "the paper's phi0, about y";
  EXPECT_NEAR(sc.start.phiRad, -15.0 * kPi / 180.0, 1e-12) << "the paper's psi0, about z";
}

TEST(SimScenarioTest, BendTeeRouteLegsGeometryAndMissionMap) {
  const Scenario sc = test::loadOrFail(test::scenarioPath("network-bend-tee.yaml"));
  const auto& legs = sc.network.legs();
  ASSERT_EQ(legs.size(), 5U);  // s1, bend1, s2, tee1, s3
  EXPECT_EQ(legs[0].kind, LegKind::Segment);
  EXPECT_EQ(legs[1].kind, LegKind::Fitting);
  EXPECT_EQ(legs[1].configuration, ConfigurationType::Bend90);
  const double bendRadiusM = 1.5 * 14 * 0.0254;
  EXPECT_NEAR(legs[1].lengthM, 0.5 * kPi * bendRadiusM, 1e-12);
  EXPECT_NEAR(legs[1].curvaturePerM, 1.0 / bendRadiusM, 1e-12);
  EXPECT_EQ(legs[3].configuration, ConfigurationType::TeeBranch);
  EXPECT_TRUE(legs[3].hasOpening);
  EXPECT_NEAR(legs[4].diameterM, 12 * 0.0254, 1e-12);
  // A left bend turns the travel axis from +x to +y; the right branch back to +x.
  EXPECT_NEAR(legs[2].entryFrame.col(0).dot(Eigen::Vector3d::UnitY()), 1.0, 1e-12);
  EXPECT_NEAR(legs[4].entryFrame.col(0).dot(Eigen::Vector3d::UnitX()), 1.0, 1e-12);
  EXPECT_NEAR(legs[2].entryPositionM.x(), 8.0 + bendRadiusM, 1e-9);
  EXPECT_NEAR(legs[2].entryPositionM.y(), bendRadiusM, 1e-9);
  // Mission map: RNAs in route order with their configuration; RNA 3 is off the route.
  const auto& map = sc.network.missionMap();
  ASSERT_EQ(map.size(), 2U);
  EXPECT_EQ(map[0].rna, 1);
  EXPECT_EQ(map[0].configuration, ConfigurationType::Bend90);
  EXPECT_DOUBLE_EQ(map[0].routeDistanceM, 8.0);
  EXPECT_EQ(map[1].rna, 2);
  EXPECT_EQ(map[1].configuration, ConfigurationType::TeeBranch);
  EXPECT_NEAR(map[1].routeDistanceM, 14.0 + legs[1].lengthM, 1e-12);
}

TEST(SimScenarioTest, TakingTheRunInsteadGivesATeeRunEntry) {
  const Scenario sc = test::loadTextOrFail(R"(
name: run
network:
  fittings:
    - {id: launch, type: end}
    - {id: tee1, type: tee, branchDirection: up, relay: {rna: 5, burialDepthM: 1}}
    - {id: capA, type: end}
    - {id: capB, type: end, relay: {rna: 6, burialDepthM: 1}}
  segments:
    - {id: s1, from: launch, to: tee1.a, lengthM: 3.0, diameterIn: 10}
    - {id: s2, from: tee1.b, to: capA, lengthM: 4.0, diameterIn: 10}
    - {id: s3, from: tee1.branch, to: capB, lengthM: 2.0, diameterIn: 9}
route:
  start: launch
  segments: [s1, s2]
)");
  ASSERT_EQ(sc.network.missionMap().size(), 1U);
  EXPECT_EQ(sc.network.missionMap()[0].configuration, ConfigurationType::TeeRun);
  EXPECT_NEAR(sc.network.routeLengthM(), 3.0 + 10 * 0.0254 + 4.0, 1e-12);
}

TEST(SimScenarioTest, PositionAlongTheNetworkNamesSegmentAndFitting) {
  const Scenario sc = test::loadOrFail(test::scenarioPath("network-bend-tee.yaml"));
  const NetworkPosition a = sc.network.positionAt(3.0, 0);
  EXPECT_EQ(a.id, "s1");
  EXPECT_DOUBLE_EQ(a.offsetM, 3.0);
  const NetworkPosition b = sc.network.positionAt(8.2, 0);
  EXPECT_EQ(b.kind, LegKind::Fitting);
  EXPECT_EQ(b.id, "bend1");
  const NetworkPosition c = sc.network.positionAt(sc.network.routeLengthM() - 1.0, 0);
  EXPECT_EQ(c.id, "s3");
  EXPECT_NEAR(c.offsetM, 4.0, 1e-9);
}

struct BrokenFile {
  const char* file;
  const char* errorFile;  // the file the error names (a scenario can name a broken param file)
  int line;
  const char* field;
  const char* problemContains;
};

class SimBrokenScenarioTest : public ::testing::TestWithParam<BrokenFile> {};

TEST_P(SimBrokenScenarioTest, ErrorNamesFileLineAndField) {
  const BrokenFile& b = GetParam();
  const std::string path = test::dataPath(b.file);
  const LoadResult<Scenario> r = loadScenario(path);
  ASSERT_FALSE(r.ok());
  const ConfigError& e = r.error();
  EXPECT_NE(e.file().find(b.errorFile), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), b.line) << e.what();
  EXPECT_EQ(e.field(), b.field) << e.what();
  EXPECT_NE(e.problem().find(b.problemContains), std::string::npos) << e.what();
  const std::string what = e.what();
  EXPECT_NE(what.find(":" + std::to_string(b.line) + ":"), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    SimFiles, SimBrokenScenarioTest,
    ::testing::Values(BrokenFile{"bad-diameter.yaml", "bad-diameter.yaml", 13,
                                 "network.segments[0].diameterIn", "outside [9, 22]"},
                      BrokenFile{"missing-length.yaml", "missing-length.yaml", 11,
                                 "network.segments[1].lengthM", "missing"},
                      BrokenFile{"syntax-error.yaml", "syntax-error.yaml", 7, "(syntax)", ""},
                      BrokenFile{"wrong-port.yaml", "wrong-port.yaml", 12, "network.segments[0]",
                                 "port 'a' must face"},
                      BrokenFile{"route-gap.yaml", "route-gap.yaml", 17, "route.segments[1]",
                                 "does not continue from"},
                      BrokenFile{"bad-bend-angle.yaml", "bad-bend-angle.yaml", 9,
                                 "network.fittings[1].angleDeg", "45, 90 or 135"},
                      BrokenFile{"uses-bad-params.yaml", "params-no-source.yaml", 5,
                                 "motor.resistanceOhm.source", "missing"},
                      BrokenFile{"control-bad-phase.yaml", "control-bad-phase.yaml", 16,
                                 "control.commands[1].phase", "expected idle, trackSpeed"},
                      BrokenFile{"control-unordered.yaml", "control-unordered.yaml", 18,
                                 "control.commands[2].atS", "strictly ascending"},
                      BrokenFile{"control-stray-setpoint.yaml", "control-stray-setpoint.yaml", 17,
                                 "control.commands[0].speedMps",
                                 "not a set-point of phase holdStill"},
                      BrokenFile{"control-bad-window.yaml", "control-bad-window.yaml", 19,
                                 "control.metrics.steadyStateTo", "unknown field"},
                      BrokenFile{"control-turn-angle.yaml", "control-turn-angle.yaml", 16,
                                 "control.commands[1].turnAngleDeg", "outside [0, 180]"}));

// ---- The control section --------------------------------------------------------------------

struct TableThreeRun {
  const char* file;
  double speedMps;
  double paperPhi0Deg;  // about y: the world's psi
  double paperPsi0Deg;  // about z: the world's phi
};

class SimTableThreeScenarioTest : public ::testing::TestWithParam<TableThreeRun> {};

TEST_P(SimTableThreeScenarioTest, DryStraightPipeStartTiltAndOneTrackSpeedCommand) {
  const TableThreeRun& run = GetParam();
  const Scenario sc = test::loadOrFail(test::scenarioPath(run.file));
  ASSERT_EQ(sc.network.legs().size(), 1U);
  EXPECT_FALSE(sc.network.legs()[0].filled) << "the Table III bench pipe was dry";
  EXPECT_NEAR(sc.network.legs()[0].diameterM, 14 * 0.0254, 1e-12);
  EXPECT_GE(sc.network.routeLengthM() - sc.start.routeOffsetM, run.speedMps * 20.0 + 5.0);
  // Mapped by axis: the paper's phi (about y) is the world's psi, its psi (about z) the phi.
  EXPECT_NEAR(sc.start.psiRad, run.paperPhi0Deg * kPi / 180.0, 1e-12);
  EXPECT_NEAR(sc.start.phiRad, run.paperPsi0Deg * kPi / 180.0, 1e-12);
  ASSERT_TRUE(sc.control.has_value());
  ASSERT_EQ(sc.control->commands.size(), 1U);
  const ScheduledCommand& c = sc.control->commands[0];
  EXPECT_EQ(c.phase, ControlPhase::TrackSpeed);
  EXPECT_DOUBLE_EQ(c.atS, 0.0);
  EXPECT_DOUBLE_EQ(c.speedMps, run.speedMps);
  EXPECT_EQ(sc.control->durationS, 20.0);
  EXPECT_EQ(sc.control->evaluatedCommand, 0);
  EXPECT_EQ(sc.control->steadyStateFromS, 10.0);
  EXPECT_EQ(sc.control->steadyStateToS, 20.0);
  EXPECT_DOUBLE_EQ(sc.control->attitudeBandDeg, 2.0);
}

INSTANTIATE_TEST_SUITE_P(SimFiles, SimTableThreeScenarioTest,
                         ::testing::Values(TableThreeRun{"table3-1.yaml", 0.1, 14, -15},
                                           TableThreeRun{"table3-2.yaml", 0.2, -13, -11},
                                           TableThreeRun{"table3-3.yaml", 0.3, -9, 5},
                                           TableThreeRun{"table3-4.yaml", 0.35, -3, 3}));

constexpr const char* kControlNetwork = R"(
name: control
network:
  fittings:
    - {id: launch, type: end}
    - {id: cap, type: end}
  segments:
    - {id: main, from: launch, to: cap, lengthM: 10.0, diameterIn: 14}
route: {start: launch, segments: [main]}
)";

TEST(SimScenarioControlTest, EveryPhaseWithItsSetPointsAndTheDefaults) {
  const Scenario sc = test::loadTextOrFail(std::string(kControlNetwork) + R"(control:
  commands:
    - {atS: 0.5, phase: idle}
    - {atS: 1.0, phase: trackSpeed, speedMps: -0.25}
    - {atS: 6.0, phase: holdStill}
    - {atS: 9.0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: -90, pipeDiameterIn: 9,
       turnRadiusDiameters: 0.75}
)");
  ASSERT_TRUE(sc.control.has_value());
  const ControlSpec& spec = *sc.control;
  ASSERT_EQ(spec.commands.size(), 4U);
  EXPECT_EQ(spec.commands[0].phase, ControlPhase::Idle);
  EXPECT_EQ(spec.commands[1].phase, ControlPhase::TrackSpeed);
  EXPECT_DOUBLE_EQ(spec.commands[1].speedMps, -0.25);
  EXPECT_EQ(spec.commands[2].phase, ControlPhase::HoldStill);
  EXPECT_DOUBLE_EQ(spec.commands[2].speedMps, 0.0);
  EXPECT_EQ(spec.commands[3].phase, ControlPhase::Turn);
  EXPECT_EQ(spec.commands[3].turnAngleDeg, 90);
  EXPECT_EQ(spec.commands[3].turnAzimuthDeg, -90);
  EXPECT_DOUBLE_EQ(spec.commands[3].pipeDiameterIn, 9.0);
  EXPECT_DOUBLE_EQ(spec.commands[3].turnRadiusDiameters, 0.75);
  EXPECT_EQ(spec.commands[3].line, 15);
  // Defaults: no duration, the first speed-holding command is evaluated, 10 % / 0.02 m/s, 2 deg.
  EXPECT_FALSE(spec.durationS.has_value());
  EXPECT_EQ(spec.evaluatedCommand, 1);
  EXPECT_FALSE(spec.steadyStateFromS.has_value());
  EXPECT_FALSE(spec.steadyStateToS.has_value());
  EXPECT_DOUBLE_EQ(spec.speedBandFraction, 0.10);
  EXPECT_DOUBLE_EQ(spec.speedBandMps, 0.02);
  EXPECT_DOUBLE_EQ(spec.attitudeBandDeg, 2.0);
  EXPECT_STREQ(toString(ControlPhase::TrackSpeed), "trackSpeed");
}

TEST(SimScenarioControlTest, NoControlSectionAndATurnOnlyScheduleEvaluateNothing) {
  EXPECT_FALSE(test::loadTextOrFail(kControlNetwork).control.has_value());
  const Scenario sc = test::loadTextOrFail(std::string(kControlNetwork) + R"(control:
  commands: [{atS: 0, phase: turn, turnAngleDeg: 45, turnAzimuthDeg: 0, pipeDiameterIn: 14,
              turnRadiusDiameters: 1.5}]
)");
  ASSERT_TRUE(sc.control.has_value());
  EXPECT_EQ(sc.control->evaluatedCommand, -1);
  EXPECT_DOUBLE_EQ(sc.control->commands[0].speedMps, 0.0) << "the firmware's default speed";
}

TEST(SimScenarioControlTest, ATurnMayGiveItsOwnSpeed) {
  const Scenario sc = test::loadTextOrFail(std::string(kControlNetwork) + R"(control:
  commands: [{atS: 0, phase: turn, turnAngleDeg: 45, turnAzimuthDeg: 0, pipeDiameterIn: 14,
              turnRadiusDiameters: 1.5, speedMps: -0.3}]
)");
  EXPECT_DOUBLE_EQ(sc.control->commands[0].speedMps, -0.3);
}

TEST(SimScenarioControlTest, ATurnPlacedByPositionNeedsTheWindowsEnd) {
  const Scenario sc = test::loadTextOrFail(std::string(kControlNetwork) + R"(control:
  commands:
    - {atS: 0, phase: trackSpeed, speedMps: 0.15}
    - {atRouteM: 2.0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 90, pipeDiameterIn: 14,
       turnRadiusDiameters: 1.5}
    - {atRouteM: 6.0, phase: turn, turnAngleDeg: 45, turnAzimuthDeg: 0, pipeDiameterIn: 14,
       turnRadiusDiameters: 1.5}
  metrics: {steadyStateFromS: 5, steadyStateToS: 10}
)");
  ASSERT_TRUE(sc.control.has_value());
  const ControlSpec& spec = *sc.control;
  ASSERT_EQ(spec.commands.size(), 3U);
  EXPECT_FALSE(spec.commands[0].atRouteM.has_value());
  ASSERT_TRUE(spec.commands[1].atRouteM.has_value());
  EXPECT_DOUBLE_EQ(*spec.commands[1].atRouteM, 2.0);
  ASSERT_TRUE(spec.commands[2].atRouteM.has_value());
  EXPECT_DOUBLE_EQ(*spec.commands[2].atRouteM, 6.0);
  EXPECT_EQ(spec.steadyStateToS, 10.0);
}

TEST(SimScenarioControlTest, MetricsNameTheEvaluatedCommand) {
  const Scenario sc = test::loadTextOrFail(std::string(kControlNetwork) + R"(control:
  durationS: 30
  commands:
    - {atS: 0, phase: trackSpeed, speedMps: 0.2}
    - {atS: 15, phase: holdStill}
  metrics: {command: 1, steadyStateFromS: 25, speedBandMps: 0.01}
)");
  ASSERT_TRUE(sc.control.has_value());
  EXPECT_EQ(sc.control->durationS, 30.0);
  EXPECT_EQ(sc.control->evaluatedCommand, 1);
  EXPECT_EQ(sc.control->steadyStateFromS, 25.0);
  EXPECT_DOUBLE_EQ(sc.control->speedBandMps, 0.01);
}

struct BrokenControl {
  const char* control;
  int line;
  const char* field;
  const char* problemContains;
};

class SimBrokenControlTest : public ::testing::TestWithParam<BrokenControl> {};

TEST_P(SimBrokenControlTest, ErrorNamesLineAndField) {
  const BrokenControl& b = GetParam();
  // kControlNetwork is 9 lines (a leading newline, 8 of YAML); "control:" is line 10.
  const LoadResult<Scenario> r =
      loadScenarioText(std::string(kControlNetwork) + b.control, "inline.yaml", PIPENAV_SOURCE_DIR);
  ASSERT_FALSE(r.ok()) << b.control;
  EXPECT_EQ(r.error().file(), "inline.yaml");
  EXPECT_EQ(r.error().line(), b.line) << r.error().what();
  EXPECT_EQ(r.error().field(), b.field) << r.error().what();
  EXPECT_NE(r.error().problem().find(b.problemContains), std::string::npos) << r.error().what();
}

INSTANTIATE_TEST_SUITE_P(
    Inline, SimBrokenControlTest,
    ::testing::Values(
        BrokenControl{"control:\n  durationS: 5\n", 11, "control.commands", "missing"},
        BrokenControl{"control:\n  commands: []\n", 11, "control.commands", "at least one"},
        BrokenControl{"control: [1, 2]\n", 10, "control", "expected a mapping"},
        BrokenControl{"control:\n  comands: []\n", 11, "control.comands", "unknown field"},
        BrokenControl{"control:\n  commands:\n    - {phase: idle}\n", 12, "control.commands[0].atS",
                      "missing"},
        BrokenControl{"control:\n  commands:\n    - {atS: -1, phase: idle}\n", 12,
                      "control.commands[0].atS", "outside [0, 86400]"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: trackSpeed}\n", 12,
                      "control.commands[0].speedMps", "missing"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: trackSpeed, speedMps: 2}\n", 12,
                      "control.commands[0].speedMps", "outside [-1.5, 1.5]"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: turn, turnAngleDeg: 90}\n", 12,
                      "control.commands[0].turnAzimuthDeg", "missing"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90.5, turnAzimuthDeg: 0}\n",
                      12, "control.commands[0].turnAngleDeg", "expected an integer"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0}\n",
                      12, "control.commands[0].pipeDiameterIn", "missing"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 30, turnRadiusDiameters: 1.5}\n",
                      13, "control.commands[0].pipeDiameterIn", "outside [9, 22]"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14}\n",
                      12, "control.commands[0].turnRadiusDiameters", "missing"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14, turnRadiusDiameters: 0.7}\n",
                      13, "control.commands[0].turnRadiusDiameters", "multiple of 0.125"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: trackSpeed, speedMps: 0.2, pipeDiameterIn: 14}\n",
                      12, "control.commands[0].pipeDiameterIn",
                      "not a set-point of phase trackSpeed"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14, turnRadiusDiameters: 1.5, speedMps: 0.04}\n",
                      13, "control.commands[0].speedMps", "at least 0.05 m/s"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14, turnRadiusDiameters: 1.5, speedMps: -0.31}\n",
                      13, "control.commands[0].speedMps", "outside [-0.3, 0.3]"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atS: 0, phase: idle, turnAzimuthDeg: 0}\n",
                      12, "control.commands[0].turnAzimuthDeg", "not a set-point of phase idle"},
        BrokenControl{"control:\n  commands:\n    - {atRouteM: 1, phase: holdStill}\n", 12,
                      "control.commands[0].atRouteM", "only a turn command is placed by position"},
        BrokenControl{
            "control:\n  commands:\n"
            "    - {atS: 0, atRouteM: 1, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
            "       pipeDiameterIn: 14, turnRadiusDiameters: 1.5}\n",
            12, "control.commands[0].atRouteM", "not both"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: trackSpeed, speedMps: 0.1}\n"
                      "    - {atRouteM: 1, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14, turnRadiusDiameters: 1.5}\n",
                      11, "control", "needs metrics.steadyStateToS"},
        BrokenControl{"control:\n  commands:\n"
                      "    - {atRouteM: 1, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14, turnRadiusDiameters: 1.5}\n"
                      "    - {atS: 30, phase: idle}\n",
                      14, "control.commands[1].atS", "place it by position too"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: trackSpeed, speedMps: 0.1}\n"
                      "    - {atRouteM: 1, phase: turn, turnAngleDeg: 90, turnAzimuthDeg: 0,\n"
                      "       pipeDiameterIn: 14, turnRadiusDiameters: 1.5}\n"
                      "  metrics: {steadyStateFromS: 1}\n",
                      15, "control.metrics", "needs steadyStateToS"},
        BrokenControl{"control:\n  durationS: 5\n  commands:\n    - {atS: 5, phase: idle}\n", 13,
                      "control.commands[0].atS", "never be sent"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: idle}\n"
                      "  metrics: {command: 0}\n",
                      13, "control.metrics.command", "trackSpeed or holdStill"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: holdStill}\n"
                      "  metrics: {command: 1}\n",
                      13, "control.metrics.command", "outside [0, 0]"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: turn, turnAngleDeg: 45, "
                      "turnAzimuthDeg: 0, pipeDiameterIn: 14, turnRadiusDiameters: 1.5}\n"
                      "  metrics: {attitudeBandDeg: 3}\n",
                      13, "control.metrics", "no trackSpeed or holdStill"},
        BrokenControl{"control:\n  commands:\n    - {atS: 2, phase: holdStill}\n"
                      "  metrics: {steadyStateFromS: 1}\n",
                      13, "control.metrics.steadyStateFromS", "outside [2, 86400]"},
        BrokenControl{"control:\n  commands:\n    - {atS: 0, phase: holdStill}\n"
                      "  metrics: {steadyStateFromS: 4, steadyStateToS: 4}\n",
                      13, "control.metrics.steadyStateToS", "must not be empty"},
        BrokenControl{"control:\n  durationS: 10\n  commands:\n    - {atS: 0, phase: holdStill}\n"
                      "  metrics: {steadyStateToS: 12}\n",
                      14, "control.metrics.steadyStateToS", "outside [0, 10]"}));

TEST(SimScenarioErrorTest, MissingFileIsReportedNotThrown) {
  const LoadResult<Scenario> r = loadScenario(test::dataPath("no-such-file.yaml"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().line(), 0);
  EXPECT_NE(r.error().problem().find("cannot open"), std::string::npos);
}

TEST(SimScenarioErrorTest, ParameterErrorNamesTheParameterFile) {
  const LoadResult<RobotParams> r = loadRobotParams(test::dataPath("params-no-source.yaml"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().file().find("params-no-source.yaml"), std::string::npos);
  EXPECT_EQ(r.error().field(), "motor.resistanceOhm.source");
  EXPECT_EQ(r.error().line(), 5);
}

TEST(SimScenarioErrorTest, InlineErrorsNameFieldsOfUnknownReferences) {
  const LoadResult<Scenario> r = loadScenarioText(R"(
name: x
network:
  fittings:
    - {id: launch, type: end}
    - {id: tee1, type: tee, branchDirection: sideways}
  segments: []
route: {start: launch, segments: []}
)",
                                                  "inline.yaml", PIPENAV_SOURCE_DIR);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field(), "network.fittings[1].branchDirection");
  EXPECT_EQ(r.error().line(), 6);
  EXPECT_EQ(r.error().file(), "inline.yaml");
}

TEST(SimScenarioErrorTest, TeePortsMustBeNamed) {
  const LoadResult<Scenario> r = loadScenarioText(R"(
name: x
network:
  fittings:
    - {id: launch, type: end}
    - {id: tee1, type: tee, branchDirection: left}
  segments:
    - {id: s1, from: launch, to: tee1, lengthM: 1, diameterIn: 12}
route: {start: launch, segments: [s1]}
)",
                                                  "inline.yaml", PIPENAV_SOURCE_DIR);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field(), "network.segments[0].to");
  EXPECT_EQ(r.error().line(), 8);
}

}  // namespace
}  // namespace hil::sim
