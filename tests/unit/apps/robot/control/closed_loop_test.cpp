// tests/unit/apps/robot/control/closed_loop_test.cpp — the motion controller in closed loop with
// hil/sim's World: the Table III starts of the seed paper (V.B, phase 1) in a 14-in pipe, the
// controller stepped at 200 Hz on the world's sensor readings converted to SI as the firmware's
// drivers do, duties applied directly.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "apps/robot/control/motion_controller.hpp"
#include "hil/sim/scenario.hpp"
#include "hil/sim/world.hpp"
#include "tests/unit/apps/robot/control/closed_loop_world.hpp"

namespace robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct RunResult {
  double finalSpeedMps = 0.0;     // mean over the last 2 s
  double settleS = -1.0;          // last time max(|phi|, |psi|) was above 3 deg
  double lateTiltDeg = 0.0;       // max(|phi|, |psi|) over the last 3 s
  double estimateErrorDeg = 0.0;  // max |phi_hat - phi|, |psi_hat - psi| over the last 3 s
  double speedOvershootMps = 0.0;
  bool jammed = false;
  bool armed = true;  // once armed after the gyro calibration, never disarmed again
};

// The firmware's SI conversions on the world's raw readings (closed_loop_world.hpp).
RunResult run(double speedMps, double phiDeg, double psiDeg, double durationS, int rollDeg = 90,
              bool filled = true) {
  const hil::sim::LoadResult<hil::sim::Scenario> loaded = hil::sim::loadScenarioText(
      closedloop::straightPipe(phiDeg, psiDeg, rollDeg, filled), "inline.yaml", PIPENAV_SOURCE_DIR);
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().what());
  hil::sim::World world(loaded.value());
  MotionController controller;
  closedloop::WorldSensors sensors;
  ControlInputs in;
  in.command = MotionCommand{MotionPhase::TrackSpeed, static_cast<float>(speedMps), 0.0f, 0.0f};
  RunResult r;
  bool everArmed = false;
  double speedSum = 0.0;
  int speedCount = 0;
  const int periods = static_cast<int>(durationS / 0.005);
  for (int k = 0; k < periods; ++k) {
    sensors.read(world, k, in);
    const ControlOutputs out = controller.step(in, 0.005f);
    // The first move waits for the gyro calibration (motion_controller_test.cpp).
    everArmed = everArmed || out.armBridges;
    r.armed = r.armed && (out.armBridges || !everArmed);
    world.setMotorDuties({out.duty[0], out.duty[1], out.duty[2]});
    world.run(5);
    const hil::sim::GroundTruth g = world.groundTruth();
    const double t = g.timeS;
    const double tiltDeg = std::fmax(std::fabs(g.phiRad), std::fabs(g.psiRad)) / kDeg;
    if (std::getenv("PN_TRACE") != nullptr && k % 40 == 0) {
      std::printf("t=%.2f phi=%.2f psi=%.2f est phi=%.2f psi=%.2f v=%.3f roll=%.1f h=%02x\n", t,
                  g.phiRad / kDeg, g.psiRad / kDeg, controller.observer().phiRad() / kDeg,
                  controller.observer().psiRad() / kDeg, g.speedMps,
                  controller.observer().rollRad() / kDeg, out.observerHealth);
    }
    if (tiltDeg > 3.0) {
      r.settleS = t;
    }
    r.speedOvershootMps = std::fmax(r.speedOvershootMps, g.speedMps - speedMps);
    if (t > durationS - 3.0) {
      r.lateTiltDeg = std::fmax(r.lateTiltDeg, tiltDeg);
      const double e = std::fmax(std::fabs(controller.observer().phiRad() - g.phiRad),
                                 std::fabs(controller.observer().psiRad() - g.psiRad));
      r.estimateErrorDeg = std::fmax(r.estimateErrorDeg, e / kDeg);
    }
    if (t > durationS - 2.0) {
      speedSum += g.speedMps;
      ++speedCount;
    }
  }
  r.finalSpeedMps = speedSum / speedCount;
  r.jammed = world.groundTruth().jammed;
  return r;
}

struct TableIIIRow {
  double speedMps;
  double phiDeg;
  double psiDeg;
};

class ClosedLoopTableIII : public ::testing::TestWithParam<TableIIIRow> {};

TEST_P(ClosedLoopTableIII, ReachesTheSpeedAndSettlesTheTilt) {
  const TableIIIRow row = GetParam();
  const RunResult r = run(row.speedMps, row.phiDeg, row.psiDeg, 10.0);
  std::printf(
      "Vd=%.2f phi0=%+.0f psi0=%+.0f: v=%.4f m/s overshoot=%.4f settle(3deg)=%.2f s "
      "late max tilt=%.2f deg estimate err=%.2f deg\n",
      row.speedMps, row.phiDeg, row.psiDeg, r.finalSpeedMps, r.speedOvershootMps, r.settleS,
      r.lateTiltDeg, r.estimateErrorDeg);
  EXPECT_TRUE(r.armed);
  EXPECT_FALSE(r.jammed);
  EXPECT_NEAR(r.finalSpeedMps, row.speedMps, 0.01);
  EXPECT_LT(r.speedOvershootMps, 0.05);
  EXPECT_LT(r.settleS, 3.5);
  EXPECT_LT(r.lateTiltDeg, 2.0);
  EXPECT_LT(r.estimateErrorDeg, 2.0);
}

INSTANTIATE_TEST_SUITE_P(PaperStarts, ClosedLoopTableIII,
                         ::testing::Values(TableIIIRow{0.1, 14.0, -15.0},
                                           TableIIIRow{0.2, -13.0, -11.0},
                                           TableIIIRow{0.3, -9.0, 5.0},
                                           TableIIIRow{0.35, -3.0, 3.0}));

}  // namespace
}  // namespace robot
