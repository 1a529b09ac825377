// tests/unit/hil/sil/control_metrics_test.cpp — the SIL report's control metrics: windows from a
// scenario's control section, settle times, steady-state RMS error and half-bands.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/control_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hil::sil {
namespace {

sim::ControlSpec trackSpeedAt(double atS, double speedMps) {
  sim::ControlSpec spec;
  sim::ScheduledCommand command;
  command.atS = atS;
  command.phase = sim::ControlPhase::TrackSpeed;
  command.speedMps = speedMps;
  spec.commands.push_back(command);
  spec.evaluatedCommand = 0;
  return spec;
}

TEST(SilControlMetricsWindow, DefaultsAreTheSecondHalfOfTheIntervalAndTheLargerSpeedBand) {
  sim::ControlSpec spec = trackSpeedAt(1.0, 0.3);
  sim::ScheduledCommand hold;
  hold.atS = 9.0004;  // counts from the millisecond it is sent
  hold.phase = sim::ControlPhase::HoldStill;
  spec.commands.push_back(hold);
  const auto w = metricWindow(spec, 20.0);
  ASSERT_TRUE(w.has_value());
  EXPECT_DOUBLE_EQ(w->commandAtS, 1.0);
  EXPECT_DOUBLE_EQ(w->intervalEndS, 9.0);
  EXPECT_DOUBLE_EQ(w->steadyFromS, 5.0);
  EXPECT_DOUBLE_EQ(w->steadyToS, 9.0);
  EXPECT_DOUBLE_EQ(w->speedSetpointMps, 0.3);
  EXPECT_NEAR(w->speedBandMps, 0.03, 1e-12);  // 10 % of 0.3 beats 0.02
  EXPECT_DOUBLE_EQ(w->attitudeBandDeg, 2.0);

  spec.evaluatedCommand = 1;  // HoldStill: set-point 0, the absolute band
  const auto still = metricWindow(spec, 20.0);
  ASSERT_TRUE(still.has_value());
  EXPECT_DOUBLE_EQ(still->speedSetpointMps, 0.0);
  EXPECT_DOUBLE_EQ(still->speedBandMps, 0.02);
  EXPECT_DOUBLE_EQ(still->intervalEndS, 20.0);
  EXPECT_DOUBLE_EQ(still->steadyFromS, 14.5);

  spec.evaluatedCommand = -1;
  EXPECT_FALSE(metricWindow(spec, 20.0).has_value());
}

TEST(SilControlMetricsWindow, ANextCommandPlacedByPositionLeavesTheEndToTheGivenWindow) {
  sim::ControlSpec spec = trackSpeedAt(0.0, 0.15);
  sim::ScheduledCommand turn;
  turn.atRouteM = 2.0;  // its atS (0) is not a time: the interval does not end there
  turn.phase = sim::ControlPhase::Turn;
  spec.commands.push_back(turn);
  spec.steadyStateFromS = 5.0;
  spec.steadyStateToS = 10.0;
  const auto w = metricWindow(spec, 25.0);
  ASSERT_TRUE(w.has_value());
  EXPECT_DOUBLE_EQ(w->intervalEndS, 25.0);
  EXPECT_DOUBLE_EQ(w->steadyFromS, 5.0);
  EXPECT_DOUBLE_EQ(w->steadyToS, 10.0);
}

TEST(SilControlMetricsWindow, AGivenWindowEndsWithTheRun) {
  sim::ControlSpec spec = trackSpeedAt(0.0, 0.1);
  spec.steadyStateFromS = 10.0;
  spec.steadyStateToS = 20.0;
  const auto full = metricWindow(spec, 30.0);
  ASSERT_TRUE(full.has_value());
  EXPECT_DOUBLE_EQ(full->steadyFromS, 10.0);
  EXPECT_DOUBLE_EQ(full->steadyToS, 20.0);
  const auto cut = metricWindow(spec, 3.0);
  ASSERT_TRUE(cut.has_value());
  EXPECT_DOUBLE_EQ(cut->intervalEndS, 3.0);
  EXPECT_GT(cut->steadyFromS, cut->steadyToS) << "empty";
  ControlMetrics metrics(*cut);
  for (int ms = 1; ms <= 3000; ++ms) {
    metrics.sample(ms / 1000.0, 0.1, 0.0, 0.0);
  }
  const MetricResult r = metrics.result();
  EXPECT_EQ(r.steadySamples, 0U);
  EXPECT_FALSE(r.speedRmsErrorMps.has_value());
  EXPECT_FALSE(r.phiBandDeg.has_value());
  EXPECT_FALSE(r.psiBandDeg.has_value());
  ASSERT_TRUE(r.speedSettleS.has_value());
  EXPECT_DOUBLE_EQ(*r.speedSettleS, 0.001);
}

MetricWindow stepWindow() {
  MetricWindow w;
  w.commandAtS = 1.0;
  w.intervalEndS = 11.0;
  w.steadyFromS = 6.0;
  w.steadyToS = 11.0;
  w.speedSetpointMps = 0.2;
  w.speedBandMps = 0.02;
  w.attitudeBandDeg = 2.0;
  return w;
}

TEST(SilControlMetrics, SettleTimesCountTheLastEntryIntoTheBand) {
  ControlMetrics metrics(stepWindow());
  for (int ms = 0; ms <= 12000; ++ms) {
    const double t = ms / 1000.0;
    // Speed: ramps to 0.2 by t = 3, a disturbance leaves the band at 4.0..4.2, back after.
    double speed = t < 1.0 ? 0.0 : std::min(0.2, 0.1 * (t - 1.0));
    if (t >= 4.0 && t < 4.2) {
      speed = 0.15;
    }
    // Attitude: phi decays linearly from 12 deg to 0 at t = 6; psi inside the band throughout.
    const double phi = t < 6.0 ? 12.0 * (6.0 - t) / 6.0 : 0.5 * std::sin(t);
    metrics.sample(t, speed, phi, 1.0);
  }
  const MetricResult r = metrics.result();
  ASSERT_TRUE(r.speedSettleS.has_value());
  EXPECT_NEAR(*r.speedSettleS, 3.2, 1e-9);  // from the command at 1 s to the re-entry at 4.2 s
  ASSERT_TRUE(r.attitudeSettleS.has_value());
  EXPECT_NEAR(*r.attitudeSettleS, 4.0, 1e-9);  // |phi| <= 2 deg from t = 5 s
  // Samples before the command and after the interval are ignored: 6.000..11.000 s.
  EXPECT_EQ(r.steadySamples, 5001U);
  ASSERT_TRUE(r.speedRmsErrorMps.has_value());
  EXPECT_NEAR(*r.speedRmsErrorMps, 0.0, 1e-12);
  ASSERT_TRUE(r.phiBandDeg.has_value());
  EXPECT_NEAR(*r.phiBandDeg, 0.5, 1e-3);  // half of the sine's peak to peak
  EXPECT_NEAR(*r.psiBandDeg, 0.0, 1e-12);
}

TEST(SilControlMetrics, NeverSettlingIsNullAndTheRmsErrorIsOverTheSteadyStateOnly) {
  ControlMetrics metrics(stepWindow());
  for (int ms = 1001; ms <= 11000; ++ms) {
    const double t = ms / 1000.0;
    // Speed alternates 0.1 / 0.3 in the steady state: RMS error 0.1, never inside the band.
    const double speed = (ms % 2 == 0) ? 0.1 : 0.3;
    metrics.sample(t, speed, t > 10.9 ? 3.0 : 0.0, -1.0);
  }
  const MetricResult r = metrics.result();
  EXPECT_FALSE(r.speedSettleS.has_value());
  EXPECT_FALSE(r.attitudeSettleS.has_value()) << "phi leaves the band before the end";
  ASSERT_TRUE(r.speedRmsErrorMps.has_value());
  EXPECT_NEAR(*r.speedRmsErrorMps, 0.1, 1e-12);
  EXPECT_NEAR(*r.phiBandDeg, 1.5, 1e-12);
}

TEST(SilControlMetrics, TheNextCommandSentEndsTheIntervalAndTheSteadyState) {
  // A turn placed by position goes at 8 s: the evaluated command's figures end there, and
  // what the turn does to the speed and the tilt afterwards does not count.
  ControlMetrics metrics(stepWindow());
  for (int ms = 0; ms <= 12000; ++ms) {
    const double t = ms / 1000.0;
    if (ms == 8000) {
      metrics.endInterval(8.0);
    }
    metrics.sample(t, t <= 8.0 ? 0.2 : 0.1, t <= 8.0 ? 0.0 : 6.0, 0.0);
  }
  EXPECT_DOUBLE_EQ(metrics.window().intervalEndS, 8.0);
  EXPECT_DOUBLE_EQ(metrics.window().steadyToS, 8.0);
  const MetricResult r = metrics.result();
  EXPECT_EQ(r.steadySamples, 2001U) << "6.000..8.000 s";
  EXPECT_NEAR(*r.speedRmsErrorMps, 0.0, 1e-12);
  EXPECT_NEAR(*r.phiBandDeg, 0.0, 1e-12);
  ASSERT_TRUE(r.attitudeSettleS.has_value());
}

}  // namespace
}  // namespace hil::sil
