// tests/unit/hil/sim/strict_input_test.cpp — the loaders refuse what they would otherwise read
// wrongly or silently: unknown and misspelt keys, repeated keys, NUL bytes, invalid UTF-8,
// directories and other non-files.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "hil/sim/robot_params.hpp"
#include "hil/sim/scenario.hpp"
#include "test_support.hpp"

namespace hil::sim {
namespace {

// A valid scenario; line 1 is "name: strict".
constexpr const char* kValid =
    "name: strict\n"                                                           // 1
    "seed: 3\n"                                                                // 2
    "network:\n"                                                               // 3
    "  fittings:\n"                                                            // 4
    "    - {id: launch, type: end}\n"                                          // 5
    "    - {id: bend1, type: bend, angleDeg: 90, direction: left}\n"           // 6
    "    - {id: cap, type: end, relay: {rna: 7, burialDepthM: 1}}\n"           // 7
    "  segments:\n"                                                            // 8
    "    - {id: s1, from: launch, to: bend1.a, lengthM: 5, diameterIn: 14}\n"  // 9
    "    - {id: s2, from: bend1.b, to: cap, lengthM: 5, diameterIn: 14}\n"     // 10
    "route: {start: launch, segments: [s1, s2]}\n"                             // 11
    "robot: {startOffsetM: 1, rollDeg: 90}\n"                                  // 12
    "control:\n"                                                               // 13
    "  durationS: 2\n"                                                         // 14
    "  commands:\n"                                                            // 15
    "    - {atS: 0.5, phase: trackSpeed, speedMps: 0.2}\n";                    // 16

LoadResult<Scenario> load(const std::string& text) {
  return loadScenarioText(text, "strict.yaml", PIPENAV_SOURCE_DIR);
}

// kValid with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

struct Refused {
  std::string text;
  int line;
  std::string field;
  std::string problemContains;
};

void expectRefused(const Refused& r) {
  const LoadResult<Scenario> result = load(r.text);
  ASSERT_FALSE(result.ok()) << r.text;
  const ConfigError& e = result.error();
  EXPECT_EQ(e.line(), r.line) << e.what();
  EXPECT_EQ(e.field(), r.field) << e.what();
  EXPECT_NE(e.problem().find(r.problemContains), std::string::npos) << e.what();
  // what() is the contract's "file:line:col: field: problem".
  EXPECT_EQ(std::string(e.what()).rfind("strict.yaml:" + std::to_string(r.line) + ":", 0), 0U)
      << e.what();
}

TEST(SimStrictInputTest, TheValidFileLoads) {
  const LoadResult<Scenario> r = load(kValid);
  ASSERT_TRUE(r.ok()) << r.error().what();
}

TEST(SimStrictInputTest, UnknownKeysAreRefusedEverywhereWithADidYouMean) {
  // The case: a misspelt optional section dropped the schedule and the run passed.
  expectRefused({edited("control:", "contrl:"), 13, "contrl", "did you mean 'control'?"});
  expectRefused({edited("seed: 3", "sede: 3"), 2, "sede", "did you mean 'seed'?"});
  expectRefused({edited("rollDeg", "rolDeg"), 12, "robot.rolDeg", "did you mean 'rollDeg'?"});
  expectRefused({edited("robot: {", "robot: {colour: red, "), 12, "robot.colour", "unknown field"});
  expectRefused({edited("direction: left}", "direction: left, radiusDiameter: 2}"), 6,
                 "network.fittings[1].radiusDiameter", "did you mean 'radiusDiameters'?"});
  expectRefused({edited("burialDepthM", "burialDepth"), 7, "network.fittings[2].relay.burialDepth",
                 "did you mean 'burialDepthM'?"});
  // A misspelt required key is named as such, not as a missing field.
  expectRefused({edited("lengthM: 5, diameterIn: 14}\n    - {id: s2",
                        "lenghtM: 5, diameterIn: 14}\n"
                        "    - {id: s2"),
                 9, "network.segments[0].lenghtM", "did you mean 'lengthM'?"});
  expectRefused(
      {edited("route: {start", "route: {strat"), 11, "route.strat", "did you mean 'start'?"});
  expectRefused(
      {edited("fittings:", "fitings:"), 4, "network.fitings", "did you mean 'fittings'?"});
  expectRefused({edited("  durationS: 2", "  duration: 2"), 14, "control.duration",
                 "did you mean 'durationS'?"});
  expectRefused({edited("speedMps: 0.2}", "speedMps: 0.2, sped: 1}"), 16,
                 "control.commands[0].sped", "unknown field"});
  // An open end is a field of an end only.
  expectRefused({edited("direction: left}", "direction: left, open: true}"), 6,
                 "network.fittings[1].open", "unknown field"});
  // No suggestion for a key unlike any.
  const LoadResult<Scenario> r = load(edited("robot: {", "robot: {zzzzzz: 1, "));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().problem().find("did you mean"), std::string::npos) << r.error().what();
}

TEST(SimStrictInputTest, DuplicateKeysAreRefused) {
  expectRefused(
      {edited("seed: 3\n", "seed: 3\nseed: 4\n"), 3, "seed", "duplicate key (first at line 2)"});
  expectRefused({edited("{atS: 0.5,", "{atS: 0.5, atS: 0.7,"), 16, "control.commands[0].atS",
                 "duplicate key"});
  expectRefused(
      {edited("rna: 7,", "rna: 7, rna: 8,"), 7, "network.fittings[2].relay.rna", "duplicate key"});
}

TEST(SimStrictInputTest, NulBytesAndInvalidUtf8AreRefusedWithTheirPlace) {
  std::string nul = kValid;
  nul.replace(nul.find("strict"), 6, std::string("str\0ct", 6));
  expectRefused({nul, 1, "(text)", "NUL byte"});
  const LoadResult<Scenario> n = load(nul);
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.error().column(), 10);
  expectRefused({edited("name: strict",
                        "name: str\xC3"
                        "(ct"),
                 1, "(text)", "invalid UTF-8 (byte 0xC3)"});
  expectRefused({edited("id: cap", "id: c\xFF"), 7, "(text)", "invalid UTF-8 (byte 0xFF)"});
  expectRefused(
      {edited("name: strict", "name: \xED\xA0\x80"), 1, "(text)", "invalid UTF-8"});  // surrogate
  expectRefused(
      {edited("name: strict", "name: \xC0\xAF"), 1, "(text)", "invalid UTF-8"});  // overlong
  // Valid UTF-8 is text like any other.
  const LoadResult<Scenario> ok = load(edited("name: strict",
                                              "name: \"Stra\xC3\x9F"
                                              "e \xE2\x86\x92 \xF0\x9F\x9A\xB0\""));
  ASSERT_TRUE(ok.ok()) << ok.error().what();
  EXPECT_EQ(ok.value().name,
            "Stra\xC3\x9F"
            "e \xE2\x86\x92 \xF0\x9F\x9A\xB0");
}

TEST(SimStrictInputTest, NonScalarKeysAreRefused) {
  expectRefused({edited("seed: 3", "[seed]: 3"), 2, "(document)", "a key must be a plain name"});
}

TEST(SimStrictInputTest, ADirectoryIsNotAScenarioNorAParameterFile) {
  const LoadResult<Scenario> dir = loadScenario(PIPENAV_SOURCE_DIR);
  ASSERT_FALSE(dir.ok());
  EXPECT_EQ(dir.error().field(), "(file)");
  EXPECT_NE(dir.error().problem().find("is a directory"), std::string::npos) << dir.error().what();
  const LoadResult<RobotParams> params = loadRobotParams(PIPENAV_SOURCE_DIR);
  ASSERT_FALSE(params.ok());
  EXPECT_NE(params.error().problem().find("is a directory"), std::string::npos);
  // A scenario whose params: names a directory fails at the parameter file, not with an abort.
  const LoadResult<Scenario> viaParams = load(edited("seed: 3\n", "seed: 3\nparams: hil\n"));
  ASSERT_FALSE(viaParams.ok());
  EXPECT_NE(viaParams.error().problem().find("is a directory"), std::string::npos)
      << viaParams.error().what();
}

TEST(SimStrictInputTest, ParameterFilesAreStrictToo) {
  std::ifstream in(defaultRobotParamsPath());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string path = ::testing::TempDir() + "strict-params.yaml";
  auto write = [&](const std::string& content) {
    std::ofstream out(path, std::ios::binary);
    out << content;
  };
  std::string misspelt = text;
  misspelt.replace(misspelt.find("gearRatio:"), 10, "gearRatoi:");
  write(misspelt);
  LoadResult<RobotParams> r = loadRobotParams(path);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().field(), "motor.gearRatoi") << r.error().what();
  EXPECT_NE(r.error().problem().find("did you mean 'gearRatio'?"), std::string::npos);
  std::string extra = text;
  extra.replace(extra.find("source:", extra.find("physicsStepS:")), 7, "sorce: x, source:");
  write(extra);
  r = loadRobotParams(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().problem().find("did you mean 'source'?"), std::string::npos)
      << r.error().what();
  write(text + "motor: {}\n");
  r = loadRobotParams(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().problem().find("duplicate key"), std::string::npos) << r.error().what();
  std::remove(path.c_str());
}

TEST(SimStrictInputTest, EveryShippedScenarioStillLoads) {
  // The strict rules must not refuse the scenarios the project ships.
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PIPENAV_SOURCE_DIR) + "/hil/scenarios")) {
    const LoadResult<Scenario> r = loadScenario(entry.path().string());
    EXPECT_TRUE(r.ok()) << entry.path() << ": " << (r.ok() ? "" : r.error().what());
    ++count;
  }
  EXPECT_GE(count, 30);
}

}  // namespace
}  // namespace hil::sim
