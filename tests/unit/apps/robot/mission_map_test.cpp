// tests/unit/apps/robot/mission_map_test.cpp — the mission map: every node and map rule, the
// EEPROM image (round trip, blank, each corruption falling back to the compiled-in map), and the
// console form with each malformed line refused and the edit buffer left as it was.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/mission_map.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace {

using robot::ConfigurationType;
using robot::MapError;
using robot::MissionMap;
using robot::MissionNode;

MissionNode bend90() { return {10, ConfigurationType::Bend90, 5000, 419, 583, 356, 12}; }
MissionNode teeRun() { return {11, ConfigurationType::TeeRun, 4000, 0, 0, 356, 0}; }
MissionNode cap() { return {12, ConfigurationType::End, 3000, 400, 340, 356, 0}; }

MissionMap threeNodes() {
  MissionMap map{};
  map.count = 3;
  map.nodes[0] = bend90();
  map.nodes[1] = teeRun();
  map.nodes[2] = cap();
  return map;
}

bool sameMap(const MissionMap& a, const MissionMap& b) {
  if (a.count != b.count) {
    return false;
  }
  for (uint8_t i = 0; i < a.count; ++i) {
    const MissionNode& x = a.nodes[i];
    const MissionNode& y = b.nodes[i];
    if (x.rna != y.rna || x.type != y.type || x.legMm != y.legMm ||
        x.peakOffsetMm != y.peakOffsetMm || x.sightAtStopMm != y.sightAtStopMm ||
        x.pipeDiameterMm != y.pipeDiameterMm || x.turnRadiusEighthD != y.turnRadiusEighthD) {
      return false;
    }
  }
  return true;
}

std::string flash(kernel::FlashString s) { return s.address; }

TEST(MissionMapTest, DefaultMapIsValidAndFindsItsRnas) {
  MissionMap map{};
  robot::defaultMissionMap(map);
  EXPECT_EQ(robot::checkMap(map), MapError::None);
  EXPECT_EQ(map.count, 7);
  // Algorithm 1: the RNA's index gives its configuration type.
  ASSERT_EQ(map.indexOf(3), 2);
  EXPECT_EQ(map.nodes[2].type, ConfigurationType::Bend90);
  EXPECT_EQ(map.indexOf(99), -1);
  EXPECT_EQ(map.indexOf(0), -1);
}

TEST(MissionMapTest, TypeNamesRoundTrip) {
  for (uint8_t i = 0; i < robot::kConfigurationTypeCount; ++i) {
    const auto type = static_cast<ConfigurationType>(i);
    ConfigurationType parsed = ConfigurationType::End;
    ASSERT_TRUE(
        robot::parseConfigurationType(flash(robot::configurationName(type)).c_str(), parsed));
    EXPECT_EQ(parsed, type);
  }
  ConfigurationType parsed = ConfigurationType::Bend45;
  EXPECT_FALSE(robot::parseConfigurationType("bend60", parsed));
  EXPECT_FALSE(robot::parseConfigurationType("bend", parsed));
  EXPECT_FALSE(robot::parseConfigurationType("bend455", parsed));
  EXPECT_EQ(parsed, ConfigurationType::Bend45);
  EXPECT_EQ(robot::configurationTurnDeg(ConfigurationType::Bend135), 135);
  EXPECT_EQ(robot::configurationTurnDeg(ConfigurationType::WyeBranch), 45);
  EXPECT_EQ(robot::configurationTurnDeg(ConfigurationType::TeeRun), 0);
  EXPECT_TRUE(robot::isPassable(ConfigurationType::TeeBranch));
  EXPECT_FALSE(robot::isPassable(ConfigurationType::Bend45));
  EXPECT_TRUE(robot::isStraightThrough(ConfigurationType::WyeRun));
  EXPECT_FALSE(robot::isStraightThrough(ConfigurationType::WyeBranch));
}

TEST(MissionMapTest, EachNodeRuleAtItsLimits) {
  struct Case {
    void (*edit)(MissionNode&);
    MapError expected;
  };
  const Case cases[] = {
      {[](MissionNode& n) { n.rna = 0; }, MapError::ZeroRna},
      {[](MissionNode& n) { n.legMm = 99; }, MapError::LegOutOfRange},
      {[](MissionNode& n) { n.legMm = 100; }, MapError::None},
      {[](MissionNode& n) { n.legMm = 2000000; }, MapError::None},
      {[](MissionNode& n) { n.legMm = 2000001; }, MapError::LegOutOfRange},
      {[](MissionNode& n) { n.peakOffsetMm = 2001; }, MapError::OffsetOutOfRange},
      {[](MissionNode& n) { n.peakOffsetMm = -2001; }, MapError::OffsetOutOfRange},
      {[](MissionNode& n) { n.peakOffsetMm = -2000; }, MapError::None},
      {[](MissionNode& n) { n.sightAtStopMm = 0; }, MapError::None},
      {[](MissionNode& n) { n.sightAtStopMm = 49; }, MapError::SightOutOfRange},
      {[](MissionNode& n) { n.sightAtStopMm = 2001; }, MapError::SightOutOfRange},
      {[](MissionNode& n) { n.pipeDiameterMm = 199; }, MapError::DiameterOutOfRange},
      {[](MissionNode& n) { n.pipeDiameterMm = 601; }, MapError::DiameterOutOfRange},
      {[](MissionNode& n) { n.turnRadiusEighthD = 3; }, MapError::RadiusOutOfRange},
      {[](MissionNode& n) { n.turnRadiusEighthD = 64; }, MapError::RadiusOutOfRange},
      {[](MissionNode& n) { n.turnRadiusEighthD = 0; }, MapError::RadiusOutOfRange},
      {[](MissionNode& n) { n.type = ConfigurationType::TeeRun; }, MapError::RadiusOutOfRange},
      {[](MissionNode& n) { n.type = static_cast<ConfigurationType>(8); },
       MapError::RadiusOutOfRange},
  };
  for (const Case& c : cases) {
    MissionNode n = bend90();
    c.edit(n);
    EXPECT_EQ(robot::checkNode(n), c.expected) << flash(robot::mapErrorName(c.expected));
  }
}

TEST(MissionMapTest, MapRules) {
  MissionMap map = threeNodes();
  EXPECT_EQ(robot::checkMap(map), MapError::None);
  map.count = 0;
  EXPECT_EQ(robot::checkMap(map), MapError::Empty);
  map = threeNodes();
  map.nodes[1].rna = map.nodes[0].rna;
  EXPECT_EQ(robot::checkMap(map), MapError::DuplicateRna);
  map = threeNodes();
  map.nodes[0] = cap();
  map.nodes[0].rna = 20;
  EXPECT_EQ(robot::checkMap(map), MapError::EndNotLast);
  map = threeNodes();
  map.count = robot::kMaxMissionNodes + 1;
  EXPECT_EQ(robot::checkMap(map), MapError::TooManyNodes);
}

TEST(MissionMapTest, ImageRoundTrip) {
  const MissionMap map = threeNodes();
  uint8_t image[robot::kMapImageMaxBytes];
  const uint16_t length = robot::serialiseMap(map, image);
  EXPECT_EQ(length, 4 + 3 * robot::kNodeImageBytes + 2);
  MissionMap read{};
  ASSERT_EQ(robot::deserialiseMap(image, length, read), robot::ImageError::None);
  EXPECT_TRUE(sameMap(read, map));
}

TEST(MissionMapTest, CrcIsCcittFalse) {
  // The catalogue check value of CRC-16/CCITT-FALSE.
  const char* digits = "123456789";
  EXPECT_EQ(robot::crc16Ccitt(reinterpret_cast<const uint8_t*>(digits), 9), 0x29B1);
}

TEST(MissionMapTest, EachImageCorruptionIsRefusedAndLeavesTheMap) {
  const MissionMap map = threeNodes();
  uint8_t good[robot::kMapImageMaxBytes];
  const uint16_t length = robot::serialiseMap(map, good);
  MissionMap before{};
  robot::defaultMissionMap(before);
  auto attempt = [&](void (*edit)(uint8_t*), uint16_t len) {
    uint8_t image[robot::kMapImageMaxBytes];
    std::memcpy(image, good, sizeof image);
    edit(image);
    MissionMap out = before;
    const robot::ImageError e = robot::deserialiseMap(image, len, out);
    EXPECT_TRUE(sameMap(out, before));
    return e;
  };
  EXPECT_EQ(attempt([](uint8_t* p) { std::memset(p, 0xFF, robot::kMapImageMaxBytes); }, length),
            robot::ImageError::BadMagic);
  EXPECT_EQ(attempt([](uint8_t* p) { p[2] = 2; }, length), robot::ImageError::BadVersion);
  EXPECT_EQ(attempt([](uint8_t*) {}, static_cast<uint16_t>(length - 1)),
            robot::ImageError::BadLength);
  EXPECT_EQ(attempt([](uint8_t* p) { p[3] = 0; }, length), robot::ImageError::BadLength);
  EXPECT_EQ(attempt([](uint8_t* p) { p[3] = 17; }, length), robot::ImageError::BadLength);
  EXPECT_EQ(attempt([](uint8_t* p) { p[9] ^= 0x01; }, length), robot::ImageError::BadCrc);
  // A well-formed image (right CRC) of a map that breaks a rule: its content is refused.
  EXPECT_EQ(attempt(
                [](uint8_t* p) {
                  p[4] = 0;
                  p[5] = 0;  // rna 0
                  const uint16_t crc = robot::crc16Ccitt(p, 4 + 3 * robot::kNodeImageBytes);
                  p[4 + 3 * robot::kNodeImageBytes] = static_cast<uint8_t>(crc >> 8);
                  p[5 + 3 * robot::kNodeImageBytes] = static_cast<uint8_t>(crc & 0xFF);
                },
                length),
            robot::ImageError::BadContent);
}

// A RAM EEPROM with avr::Eeprom's static read/update (blank = 0xFF, as the chip ships).
struct RamEeprom {
  static uint8_t bytes[4096];
  static bool busy;
  static void erase() { std::memset(bytes, 0xFF, sizeof bytes); }
  static bool read(uint16_t address, uint8_t* out, uint16_t length) {
    if (address > sizeof bytes || length > sizeof bytes - address) {
      return false;
    }
    std::memcpy(out, bytes + address, length);
    return true;
  }
  static bool update(uint16_t address, const uint8_t* data, uint16_t length) {
    if (busy || address > sizeof bytes || length > sizeof bytes - address) {
      return false;
    }
    std::memcpy(bytes + address, data, length);
    return true;
  }
};
uint8_t RamEeprom::bytes[4096];
bool RamEeprom::busy = false;

TEST(MissionMapStoreTest, BlankEepromFallsBackToTheDefaultAndSaysSo) {
  RamEeprom::erase();
  robot::MissionMapStore<RamEeprom, 64> store;
  MissionMap map = threeNodes();
  robot::ImageError error = robot::ImageError::None;
  EXPECT_EQ(store.load(map, error), robot::MapSource::Default);
  EXPECT_EQ(error, robot::ImageError::BadMagic);
  MissionMap expected{};
  robot::defaultMissionMap(expected);
  EXPECT_TRUE(sameMap(map, expected));
}

TEST(MissionMapStoreTest, SavedMapLoadsBackAndACorruptByteFallsBack) {
  RamEeprom::erase();
  RamEeprom::busy = false;
  robot::MissionMapStore<RamEeprom, 64> store;
  ASSERT_TRUE(store.save(threeNodes()));
  MissionMap map{};
  robot::ImageError error = robot::ImageError::BadMagic;
  EXPECT_EQ(store.load(map, error), robot::MapSource::Eeprom);
  EXPECT_EQ(error, robot::ImageError::None);
  EXPECT_TRUE(sameMap(map, threeNodes()));

  RamEeprom::bytes[64 + 10] ^= 0x40;  // one flipped bit in a node
  EXPECT_EQ(store.load(map, error), robot::MapSource::Default);
  EXPECT_EQ(error, robot::ImageError::BadCrc);
  EXPECT_EQ(map.count, 7);
  RamEeprom::bytes[64 + 3] = 200;  // a count beyond the image: read no further than the image
  EXPECT_EQ(store.load(map, error), robot::MapSource::Default);
  EXPECT_EQ(error, robot::ImageError::BadLength);
}

TEST(MissionMapStoreTest, SaveRefusesABadMapAndABusyStorage) {
  RamEeprom::erase();
  robot::MissionMapStore<RamEeprom> store;
  MissionMap bad = threeNodes();
  bad.nodes[2].legMm = 5;
  EXPECT_FALSE(store.save(bad));
  RamEeprom::busy = true;
  EXPECT_FALSE(store.save(threeNodes()));
  RamEeprom::busy = false;
  MissionMap map{};
  robot::ImageError error = robot::ImageError::None;
  EXPECT_EQ(store.load(map, error), robot::MapSource::Default);  // nothing was written
}

struct ConsoleOutcome {
  robot::MapAction action;
  std::string reply;
};

ConsoleOutcome runLine(const std::string& text, MissionMap& edit) {
  std::string line = text;
  char storage[161];
  common::TextBuffer reply(storage, sizeof storage);
  const robot::MapAction action = robot::runMapCommand(&line[0], edit, reply);
  EXPECT_FALSE(reply.hasOverflowed()) << text;
  return {action, reply.text()};
}

TEST(MapConsoleTest, BuildApplyAndSaveAMap) {
  MissionMap edit{};
  robot::defaultMissionMap(edit);
  EXPECT_EQ(runLine("map clear", edit).reply, "ok map nodes=0");
  EXPECT_EQ(edit.count, 0);
  EXPECT_EQ(runLine("map apply", edit).reply, "error: map: empty");
  ConsoleOutcome o = runLine("map add 10 bend90 5000 419 583 356 12", edit);
  EXPECT_EQ(o.action, robot::MapAction::Edited);
  EXPECT_EQ(o.reply, "ok map nodes=1");
  EXPECT_EQ(runLine("map add 11 teeRun 4000 0 0 356 0", edit).action, robot::MapAction::Edited);
  EXPECT_EQ(runLine("map add 12 end 3000 400 340 356 0", edit).action, robot::MapAction::Edited);
  EXPECT_EQ(runLine("map add 13 teeRun 1250000 -15 0 356 0", edit).reply, "ok map nodes=4");
  EXPECT_EQ(edit.nodes[3].legMm, 1250000U);
  EXPECT_EQ(edit.nodes[3].peakOffsetMm, -15);
  edit.count = 3;
  EXPECT_TRUE(sameMap(edit, threeNodes()));
  EXPECT_EQ(runLine("map", edit).reply, "ok map nodes=3 check=none");
  o = runLine("map apply", edit);
  EXPECT_EQ(o.action, robot::MapAction::Apply);
  EXPECT_EQ(o.reply, "ok map applied nodes=3");
  EXPECT_EQ(runLine("map save", edit).action, robot::MapAction::Save);
  o = runLine("map default", edit);
  EXPECT_EQ(o.action, robot::MapAction::Default);
  EXPECT_EQ(edit.count, 7);
}

TEST(MapConsoleTest, MalformedLinesAreRefusedAndChangeNothing) {
  MissionMap edit = threeNodes();
  edit.count = 2;  // room for one more
  const MissionMap before = edit;
  const char* bad[] = {
      "map add 13 bend60 5000 0 0 356 12",      // unknown type
      "map add 13 bend90 5000 0 0 356",         // too few fields
      "map add 13 bend90 5000 0 0 356 12 1",    // too many fields
      "map add 0 bend90 5000 0 0 356 12",       // rna 0
      "map add 70000 bend90 5000 0 0 356 12",   // rna too large
      "map add 13 bend90 50 0 0 356 12",        // leg too short
      "map add 13 bend90 5000x 0 0 356 12",     // not a number
      "map add 13 bend90 -5000 0 0 356 12",     // negative leg
      "map add 13 bend90 2000001 0 0 356 12",   // leg beyond 2 km
      "map add 13 bend90 12000000 0 0 356 12",  // too many digits
      "map add 13 bend90 5000 2500 0 356 12",   // offset too far
      "map add 13 bend90 5000 0 30 356 12",     // sight too short
      "map add 13 bend90 5000 0 0 100 12",      // diameter
      "map add 13 bend90 5000 0 0 356 0",       // a turn without a radius
      "map add 13 teeRun 5000 0 0 356 6",       // a run with a radius
      "map add 10 bend90 5000 0 0 356 12",      // duplicate rna
      "map add 13 bend90 5000 0 0 356 300",     // radius beyond a byte
      "map fly",                                // unknown verb
      "map clear now",                          // extra word
  };
  for (const char* line : bad) {
    const ConsoleOutcome o = runLine(line, edit);
    EXPECT_EQ(o.action, robot::MapAction::None) << line;
    EXPECT_EQ(o.reply.rfind("error: ", 0), 0U) << line << " -> " << o.reply;
    EXPECT_TRUE(sameMap(edit, before)) << line;
  }
  // Not a map command: no reply, nothing done (the motion console may take it).
  EXPECT_EQ(runLine("motion hold", edit).reply, "");
  EXPECT_EQ(runLine("motion hold", edit).action, robot::MapAction::None);
}

TEST(MapConsoleTest, AFullMapRefusesAnotherNodeAndSaveChecksTheWholeMap) {
  MissionMap edit{};
  for (uint16_t i = 0; i < robot::kMaxMissionNodes; ++i) {
    const std::string line = "map add " + std::to_string(i + 1) + " teeRun 1000 0 0 356 0";
    ASSERT_EQ(runLine(line, edit).action, robot::MapAction::Edited) << line;
  }
  EXPECT_EQ(runLine("map add 99 teeRun 1000 0 0 356 0", edit).reply, "error: map full");
  edit.count = 2;
  edit.nodes[0] = cap();  // the end first
  EXPECT_EQ(runLine("map save", edit).reply, "error: map: end before the last node");
}

}  // namespace
