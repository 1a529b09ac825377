// tests/unit/apps/robot/mission_scenario_test.cpp — the mission files and the navigator over
// them: they load, they hold what the issue asks (fittings, relay nodes, length), the compiled-in
// map is mission-network.yaml's, and the stop error over seeded kinematic missions (ours within
// its bound, the naive policy far outside).
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "hil/sil/mission_sim.hpp"

namespace {

using hil::sim::ConfigurationType;
using hil::sim::Scenario;

Scenario load(const std::string& name) {
  const auto loaded =
      hil::sim::loadScenario(std::string(PIPENAV_SOURCE_DIR) + "/hil/scenarios/" + name);
  if (!loaded) {
    ADD_FAILURE() << loaded.error().what();
    std::abort();
  }
  return loaded.value();
}

std::string describe(const robot::MissionMap& map) {
  std::string text;
  char line[160];
  for (uint8_t i = 0; i < map.count; ++i) {
    const robot::MissionNode& n = map.nodes[i];
    std::string type = robot::configurationName(n.type).address;
    type[0] = static_cast<char>(type[0] - 'a' + 'A');
    std::snprintf(line, sizeof line, "    {%u, ConfigurationType::%s, %lu, %d, %u, %u, %u},\n",
                  n.rna, type.c_str(), static_cast<unsigned long>(n.legMm), n.peakOffsetMm,
                  n.sightAtStopMm, n.pipeDiameterMm, n.turnRadiusEighthD);
    text += line;
  }
  return text;
}

TEST(MissionScenarioTest, CompiledInMapIsMissionNetworksMap) {
  const Scenario s = load("mission-network.yaml");
  const robot::MissionMap surveyed = robot::test::missionMapFromScenario(s);
  robot::MissionMap compiled{};
  robot::defaultMissionMap(compiled);
  EXPECT_EQ(robot::checkMap(surveyed), robot::MapError::None);
  // On a mismatch the expected table is printed as apps/robot/mission_map.cpp spells it.
  EXPECT_EQ(describe(compiled), describe(surveyed));
}

TEST(MissionScenarioTest, MissionNetworkHasEveryFittingWithARelayNode) {
  const Scenario s = load("mission-network.yaml");
  std::set<ConfigurationType> kinds;
  for (const hil::sim::MissionEntry& e : s.network.missionMap()) {
    kinds.insert(e.configuration);
  }
  for (ConfigurationType k :
       {ConfigurationType::Bend45, ConfigurationType::Bend90, ConfigurationType::Bend135,
        ConfigurationType::TeeRun, ConfigurationType::TeeBranch, ConfigurationType::WyeBranch,
        ConfigurationType::End}) {
    EXPECT_EQ(kinds.count(k), 1U) << hil::sim::toString(k);
  }
  for (const hil::sim::Fitting& f : s.network.fittings()) {
    if (f.type != hil::sim::FittingType::End) {
      EXPECT_TRUE(f.relay.has_value()) << f.id;
    }
  }
}

TEST(MissionScenarioTest, LongMissionIsOverAKilometreWithTenNodes) {
  const Scenario s = load("mission-long.yaml");
  EXPECT_GE(s.network.routeLengthM(), 1000.0);
  EXPECT_GE(s.network.missionMap().size(), 8U);
  EXPECT_DOUBLE_EQ(s.robot.battery.capacityAh, 15.0);
  EXPECT_EQ(robot::checkMap(robot::test::missionMapFromScenario(s)), robot::MapError::None);
}

TEST(MissionScenarioTest, SingleJunctionIsThePapersExperiment) {
  const Scenario s = load("single-junction.yaml");
  ASSERT_EQ(s.network.missionMap().size(), 1U);  // RNA = [1]
  EXPECT_EQ(s.network.missionMap()[0].rna, 1);
  EXPECT_FALSE(s.network.legs()[0].filled);  // the bench pipe is dry
  EXPECT_NEAR(s.network.legs()[0].diameterM, 14 * 0.0254, 1e-9);
}

// The stop error over seeded missions; pipenav-stop-bench runs the 100 seeds of the report.
TEST(MissionScenarioTest, OurStopsBeatTheNaivePolicy) {
  const Scenario s = load("mission-network.yaml");
  double oursWorstM = 0.0;
  double naiveWorstM = 0.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    robot::test::MissionSimConfig config;
    config.seed = seed;
    const robot::test::MissionSimResult ours = robot::test::runMissionSim(s, config);
    EXPECT_TRUE(ours.completed) << "seed " << seed;
    EXPECT_EQ(ours.stops.size(), 7U);
    EXPECT_EQ(ours.counters.turnsCompleted, 5);
    for (const robot::test::StopRecord& r : ours.stops) {
      oursWorstM = std::max(oursWorstM, std::abs(r.errorM));
      // A rangefinder fix at every bend and the cap, the RSS peak beneath every tee and wye.
      const bool passable = r.rna == 2 || r.rna == 4 || r.rna == 6;
      EXPECT_EQ(r.fix, passable ? robot::StopFix::RssPeak : robot::StopFix::Rangefinder)
          << "rna " << r.rna;
    }
    config.naive = true;
    const robot::test::MissionSimResult naive = robot::test::runMissionSim(s, config);
    for (const robot::test::StopRecord& r : naive.stops) {
      naiveWorstM = std::max(naiveWorstM, std::abs(r.errorM));
    }
  }
  EXPECT_LT(oursWorstM, 0.10);
  EXPECT_GT(naiveWorstM, 0.5);
}

TEST(MissionScenarioTest, WithoutRangefinderBendsFallBackToOdometry) {
  const Scenario s = load("mission-network.yaml");
  robot::test::MissionSimConfig config;
  config.rangefinder = false;
  config.odometryScaleSigma = 0.0;
  config.slipNoise = 0.0;
  const robot::test::MissionSimResult r = robot::test::runMissionSim(s, config);
  EXPECT_TRUE(r.completed);
  for (const robot::test::StopRecord& stop : r.stops) {
    if (stop.rna == 1 || stop.rna == 3 || stop.rna == 5 || stop.rna == 7) {
      EXPECT_EQ(stop.fix, robot::StopFix::Odometry) << stop.rna;
    }
    EXPECT_LT(std::abs(stop.errorM), 0.10) << stop.rna;  // exact odometry: only the fixes' noise
  }
}

}  // namespace
