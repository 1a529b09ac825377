// tests/unit/apps/robot/stop_estimator_test.cpp — the stop point estimator on synthetic RSS
// profiles from the radio model (hil/sim's RadioChannel: its PER, plus RSSI noise) beneath a
// buried node, with odometry off by a scale error; the rangefinder fix; each gate and fallback.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/stop_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "hil/sim/radio_channel.hpp"
#include "hil/sim/robot_params.hpp"

namespace {

using robot::ConfigurationType;
using robot::MissionNode;
using robot::StopEstimator;
using robot::StopFix;

hil::sim::RadioParams radioParams() {
  const auto params =
      hil::sim::loadRobotParams(std::string(PIPENAV_SOURCE_DIR) + "/hil/sim/params/robot.yaml");
  if (!params) {
    ADD_FAILURE() << params.error().what();
    return {};
  }
  return params.value().radio;
}

// RSS of a node buried `burialM` above a 14-in pipe at horizontal distance `hM` (World's slant
// path through water, soil and air).
double rssAt(const hil::sim::RadioChannel& channel, double hM, double burialM) {
  const double insideM = 0.1778;
  const double layersM = insideM + burialM + 0.3;
  const double slant = std::sqrt(hM * hM + layersM * layersM) / layersM;
  hil::sim::RadioPath path;
  path.waterM = insideM * slant;
  path.soilM = burialM * slant;
  path.airM = 0.3 * slant;
  path.throughPipeWall = true;
  return channel.rssiDbm(path);
}

struct Pass {
  double trueStopM;  // where the stop point really is, true metres
  double scale;      // odometry metres per true metre
  double rssiNoiseDb;
  double levelShiftDb;  // added to every RSS (a different soil, transmitter)
};

// Drives the estimator through a pass beneath a tee run's node at 3 cm/s, adverts every 50 ms,
// lost by the model's PER; returns the target in true metres.
double runPass(const MissionNode& node, const Pass& p, uint64_t seed, StopEstimator& e) {
  const hil::sim::RadioChannel channel(radioParams());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double antennaM = p.trueStopM + 0.001 * node.peakOffsetMm;
  e.begin(node, 0.0f);
  for (double x = antennaM - 3.0; x < antennaM + 3.0 && !e.isPeakDone(); x += 0.0015) {
    const double odometryM = x * p.scale;
    const double dbm = rssAt(channel, x - antennaM, 1.0) + p.levelShiftDb;
    if (uniform(rng) >= channel.packetErrorRate(dbm, 12)) {
      e.addRss(static_cast<float>(odometryM),
               static_cast<int16_t>(std::lround(dbm + p.rssiNoiseDb * gauss(rng))));
    }
    e.update(static_cast<float>(odometryM));
  }
  return e.targetM() / p.scale;
}

const MissionNode kTeeRun = {2, ConfigurationType::TeeRun, 6000, 0, 0, 356, 0};
const MissionNode kTeeBranch = {3, ConfigurationType::TeeBranch, 6000, 178, 0, 356, 6};
const MissionNode kBend = {4, ConfigurationType::Bend90, 6000, 419, 410, 356, 12};

TEST(StopEstimatorTest, BeginPredictsFromTheLeg) {
  StopEstimator e;
  e.begin(kBend, 10.0f);
  EXPECT_FLOAT_EQ(e.predictedM(), 16.0f);
  EXPECT_FLOAT_EQ(e.targetM(), 16.0f);
  EXPECT_EQ(e.fix(), StopFix::Odometry);
  e.begin(kBend, 10.0f, 1.02f);  // odometry reads 2 % long
  EXPECT_FLOAT_EQ(e.predictedM(), 10.0f + 6.12f);
}

TEST(StopEstimatorTest, RssPeakFindsTheNodeDespiteOdometryError) {
  // The robot's odometry is 0.4 m out at the node (scale 1.02 over the 6 m leg is 0.12 m, plus
  // the stop point 0.25 m away from where the map says).
  double worstM = 0.0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    StopEstimator e;
    const double trueStopM = 6.25;
    const double targetM = runPass(kTeeRun, {trueStopM, 1.02, 1.5, 0.0}, seed, e);
    ASSERT_EQ(e.fix(), StopFix::RssPeak) << "seed " << seed;
    worstM = std::max(worstM, std::abs(targetM - trueStopM));
  }
  EXPECT_LT(worstM, 0.06);
}

TEST(StopEstimatorTest, BranchNodeStopsAtTheInletShortOfThePeak) {
  StopEstimator e;
  const double targetM = runPass(kTeeBranch, {5.9, 1.0, 1.5, 0.0}, 7, e);
  ASSERT_EQ(e.fix(), StopFix::RssPeak);
  EXPECT_NEAR(e.peakM(), 5.9 + 0.178, 0.06);
  EXPECT_NEAR(targetM, 5.9, 0.06);
}

TEST(StopEstimatorTest, PeakDoesNotDependOnTheAbsoluteLevel) {
  // Without noise and loss the profile shifted by +3 dB gives the same centre.
  StopEstimator a;
  StopEstimator b;
  const double ta = runPass(kTeeRun, {6.0, 1.0, 0.0, 0.0}, 3, a);
  const double tb = runPass(kTeeRun, {6.0, 1.0, 0.0, 3.0}, 3, b);
  ASSERT_EQ(a.fix(), StopFix::RssPeak);
  ASSERT_EQ(b.fix(), StopFix::RssPeak);
  EXPECT_NEAR(ta, 6.0, 0.02);
  EXPECT_NEAR(tb, ta, 0.03);
}

TEST(StopEstimatorTest, APeakOutsideTheGateIsRefused) {
  // The node is 3 m beyond dead reckoning: gate 1 m + 5 % of 6 m. The profile is recorded (the
  // first packet opens the window only within the gate) but its centre is refused.
  StopEstimator e;
  const double targetM = runPass(kTeeRun, {9.0, 1.0, 1.5, 0.0}, 5, e);
  EXPECT_TRUE(e.isPeakDone());
  EXPECT_TRUE(e.peakFailed());
  EXPECT_EQ(e.fix(), StopFix::Odometry);
  EXPECT_FLOAT_EQ(static_cast<float>(targetM), 6.0f);
}

TEST(StopEstimatorTest, TooFewSamplesGiveNoFix) {
  StopEstimator e;
  e.begin(kTeeRun, 0.0f);
  for (int i = 0; i < 5; ++i) {
    e.addRss(5.9f + 0.01f * static_cast<float>(i), -77);
  }
  e.update(7.0f);  // silent for 1 m past the maximum
  EXPECT_TRUE(e.isPeakDone());
  EXPECT_TRUE(e.peakFailed());
  EXPECT_EQ(e.fix(), StopFix::Odometry);
  EXPECT_EQ(e.rssSamples(), 5);
}

TEST(StopEstimatorTest, AnIsolatedEarlyPacketDoesNotOpenTheWindow) {
  // A 110 m leg (gate 1 m + 5.5 m): two lucky packets 4.5 m before the antenna, then silence.
  // A window opened there would end (3.84 m on) before the real profile is over; it opens
  // again at the real profile instead.
  const MissionNode node = {2, ConfigurationType::TeeRun, 110000, 0, 0, 356, 0};
  StopEstimator e;
  e.begin(node, 0.0f);
  e.addRss(105.5f, -83);
  e.addRss(105.51f, -83);
  for (double x = 105.6; x < 112.5 && !e.isPeakDone(); x += 0.003) {
    const double h = x - 110.0;
    if (std::abs(h) < 1.2) {
      e.addRss(static_cast<float>(x), static_cast<int16_t>(std::lround(-77.0 - 4.0 * h * h)));
    }
    e.update(static_cast<float>(x));
  }
  ASSERT_EQ(e.fix(), StopFix::RssPeak);
  EXPECT_NEAR(e.targetM(), 110.0f, 0.02f);
}

TEST(StopEstimatorTest, AProfileCutOffOnOneSideGivesNoFix) {
  // The leg began 0.5 m before the antenna, inside its range: the rising side is missing and
  // a centroid would lie late. Dead reckoning is kept instead.
  StopEstimator e;
  e.begin(kTeeRun, 0.0f);
  for (double x = 5.5; x < 8.0 && !e.isPeakDone(); x += 0.003) {
    const double h = x - 6.0;
    if (std::abs(h) < 1.0) {
      e.addRss(static_cast<float>(x), static_cast<int16_t>(std::lround(-76.0 - 5.0 * h * h)));
    }
    e.update(static_cast<float>(x));
  }
  EXPECT_TRUE(e.isPeakDone());
  EXPECT_TRUE(e.peakFailed());
  EXPECT_EQ(e.fix(), StopFix::Odometry);
}

TEST(StopEstimatorTest, TheProfileIsFrozenOnceUsed) {
  StopEstimator e;
  runPass(kTeeRun, {6.0, 1.0, 1.5, 0.0}, 9, e);
  ASSERT_EQ(e.fix(), StopFix::RssPeak);
  const float before = e.targetM();
  for (int i = 0; i < 200; ++i) {
    e.addRss(5.0f, -60);  // strong packets while backing up must not move it
  }
  EXPECT_FLOAT_EQ(e.targetM(), before);
}

TEST(StopEstimatorTest, BendIgnoresRssAndTakesTheRangefinder) {
  StopEstimator e;
  e.begin(kBend, 0.0f);
  for (int i = 0; i < 100; ++i) {
    e.addRss(5.5f + 0.01f * static_cast<float>(i), -70);
  }
  e.update(7.0f);
  EXPECT_FALSE(e.isPeakDone());  // a bend's antenna is over the turn: no pass beneath
  EXPECT_EQ(e.rssSamples(), 0);
  // The wall is mapped 0.41 m ahead at the stop point; the stop point is at odometry 5.8 m.
  std::mt19937_64 rng(1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (double x = 3.5; x < 5.8; x += 0.02) {
    const double rangeM = (5.8 - x) + 0.41;
    e.addRange(static_cast<float>(x),
               static_cast<float>(rangeM + gauss(rng) * (0.005 + 0.01 * rangeM)));
  }
  EXPECT_EQ(e.fix(), StopFix::Rangefinder);
  EXPECT_NEAR(e.targetM(), 5.8f, 0.01f);
}

TEST(StopEstimatorTest, RangeReadingsOutsideTheWindowOrTheGateAreIgnored) {
  StopEstimator e;
  e.begin(kBend, 0.0f);
  for (int i = 0; i < 10; ++i) {
    e.addRange(2.0f, 2.5f);   // beyond the use window (0.41 + 1.5 m)
    e.addRange(6.0f, 0.05f);  // well inside the mapped sight: another obstacle
  }
  EXPECT_EQ(e.fix(), StopFix::Odometry);
  for (int i = 0; i < 10; ++i) {
    e.addRange(2.5f, 1.0f);  // says the stop point is at 3.09 m: 2.9 m from dead reckoning
  }
  EXPECT_EQ(e.fix(), StopFix::Odometry);
  EXPECT_EQ(e.gatedFixes(), 10);
  for (int i = 0; i < 4; ++i) {
    e.addRange(5.0f, 1.21f);
  }
  EXPECT_EQ(e.fix(), StopFix::Odometry);  // four readings are not yet a fix
  e.addRange(5.0f, 1.21f);
  EXPECT_EQ(e.fix(), StopFix::Rangefinder);
  EXPECT_NEAR(e.targetM(), 5.8f, 1e-4f);
}

TEST(StopEstimatorTest, NoSightMappedNoRangeFix) {
  StopEstimator e;
  e.begin(kTeeRun, 0.0f);
  for (int i = 0; i < 10; ++i) {
    e.addRange(5.0f, 0.5f);
  }
  EXPECT_EQ(e.fix(), StopFix::Odometry);
}

}  // namespace
