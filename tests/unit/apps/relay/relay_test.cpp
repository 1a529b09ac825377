// tests/unit/apps/relay/relay_test.cpp — the relay node: configuration image and its safe state,
// advertiser, DET exchange with the robot's session (exactly once over a lossy, duplicating,
// reordering channel), leaving service, console commands, uplink lines.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "apps/relay/relay_config.hpp"
#include "apps/relay/relay_console.hpp"
#include "apps/relay/relay_node.hpp"
#include "apps/relay/uplink.hpp"
#include "apps/session/robot_session.hpp"

namespace relay {
namespace {

using session::Outgoing;
using session::PacketType;

const session::Key kKey = {{0x10, 0x32, 0x54, 0x76, 0x98, 0xba, 0xdc, 0xfe, 0x01, 0x23, 0x45, 0x67,
                            0x89, 0xab, 0xcd, 0xef}};

RelayConfig validConfig(uint16_t rna = 7) {
  RelayConfig config = {};
  config.rna = rna;
  config.command = {3, 0, 90, 90, 356, 12};
  config.key = kKey;
  config.isInServiceAtBoot = true;
  return config;
}

// The host's stand-in for avr::Eeprom: 4 KiB of erased (0xFF) bytes.
struct RamEeprom {
  std::vector<uint8_t> bytes = std::vector<uint8_t>(4096, 0xFF);
  bool read(uint16_t address, uint8_t* out, uint16_t length) {
    if (address + length > bytes.size())
      return false;
    std::memcpy(out, &bytes[address], length);
    return true;
  }
  bool update(uint16_t address, const uint8_t* data, uint16_t length) {
    if (address + length > bytes.size())
      return false;
    std::memcpy(&bytes[address], data, length);
    return true;
  }
};

std::string lineOf(const UplinkEvent& event, uint16_t rna) {
  char text[kUplinkLineCapacity];
  common::TextBuffer out(text, sizeof text);
  formatUplinkLine(event, rna, out);
  EXPECT_FALSE(out.hasOverflowed());
  return out.text();
}

// --- configuration ---

TEST(RelayConfig, RoundTripsThroughStorage) {
  RamEeprom eeprom;
  ConfigStore<RamEeprom> store(eeprom);
  RelayConfig loaded = {};
  EXPECT_EQ(ConfigStatus::Blank, store.load(loaded));
  ASSERT_TRUE(store.save(validConfig()));
  ASSERT_EQ(ConfigStatus::Ok, store.load(loaded));
  EXPECT_EQ(7, loaded.rna);
  EXPECT_EQ(356, loaded.command.pipeDiameterMm);
  EXPECT_EQ(0, std::memcmp(kKey.bytes, loaded.key.bytes, 16));
  EXPECT_EQ('R', eeprom.bytes[0]);
  EXPECT_EQ(kConfigLayoutVersion, eeprom.bytes[2]);
}

TEST(RelayConfig, EveryCorruptionOfTheImageIsRefused) {
  uint8_t image[kConfigImageBytes];
  encodeConfig(validConfig(), image);
  for (int byte = 0; byte < kConfigImageBytes; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      uint8_t bad[kConfigImageBytes];
      std::memcpy(bad, image, sizeof bad);
      bad[byte] ^= static_cast<uint8_t>(1 << bit);
      RelayConfig config = validConfig(99);
      EXPECT_NE(ConfigStatus::Ok, decodeConfig(bad, config)) << byte << ":" << bit;
      EXPECT_EQ(99, config.rna) << "unchanged on refusal";
    }
  }
  uint8_t bad[kConfigImageBytes];
  std::memcpy(bad, image, sizeof bad);
  bad[2] = 2;
  RelayConfig config;
  EXPECT_EQ(ConfigStatus::BadVersion, decodeConfig(bad, config));
  bad[0] = 'X';
  EXPECT_EQ(ConfigStatus::BadMagic, decodeConfig(bad, config));
  std::memcpy(bad, image, sizeof bad);
  bad[20] ^= 1;
  EXPECT_EQ(ConfigStatus::BadCrc, decodeConfig(bad, config));
}

TEST(RelayConfig, RangesAreChecked) {
  RelayConfig c = validConfig();
  c.rna = 0;
  EXPECT_EQ(ConfigStatus::BadRna, checkConfig(c));
  c.rna = 0xFFFF;
  EXPECT_EQ(ConfigStatus::BadRna, checkConfig(c));
  c = validConfig();
  c.command.pipeDiameterMm = 0;  // a turn without its geometry
  EXPECT_EQ(ConfigStatus::BadCommand, checkConfig(c));
  c = validConfig();
  c.command.phase = 4;
  EXPECT_EQ(ConfigStatus::BadCommand, checkConfig(c));
  c = validConfig();
  std::memset(c.key.bytes, 0xFF, 16);
  EXPECT_EQ(ConfigStatus::KeyNotSet, checkConfig(c));
  std::memset(c.key.bytes, 0x00, 16);
  EXPECT_EQ(ConfigStatus::KeyNotSet, checkConfig(c));
  RamEeprom eeprom;
  ConfigStore<RamEeprom> store(eeprom);
  EXPECT_FALSE(store.save(c));
  EXPECT_EQ(0xFF, eeprom.bytes[0]) << "an invalid configuration is never written";
}

TEST(RelayNode, BlankOrCorruptEepromGivesASilentUnconfiguredNode) {
  for (int corrupt = 0; corrupt < 2; ++corrupt) {
    RamEeprom eeprom;
    ConfigStore<RamEeprom> store(eeprom);
    if (corrupt != 0) {
      ASSERT_TRUE(store.save(validConfig()));
      eeprom.bytes[5] ^= 0x40;  // the RNA's high byte
    }
    RelayConfig config;
    const ConfigStatus status = store.load(config);
    RelayNode node;
    UplinkEvent event;
    node.begin(status == ConfigStatus::Ok ? &config : nullptr, status, 0, event);
    EXPECT_EQ(RelayState::Unconfigured, node.state());
    EXPECT_EQ(corrupt != 0 ? "PNU1 t_ms=0 rna=0 ev=boot config=bad_crc state=0"
                           : "PNU1 t_ms=0 rna=0 ev=boot config=blank state=0",
              lineOf(event, node.config().rna));
    Outgoing out;
    for (uint32_t t = 0; t < 2000; t += 10)
      EXPECT_FALSE(node.pollAdvertiser(t, out));
    // The robot's Done gets no command.
    session::Packet done = session::makePacket(PacketType::Done, 0, 7, 3);
    uint8_t bytes[session::kMaxPacketBytes];
    const uint8_t length = session::encode(done, bytes);
    EXPECT_FALSE(node.onDetPacket(bytes, length, -60, 100, out, event));
    UplinkEvent ignored;
    node.setInService(true, 200, ignored);
    EXPECT_EQ(RelayState::Unconfigured, node.state());
    // Configured over the console: saved, then the node starts on it.
    const RelayConfig fixed = validConfig(7);
    ASSERT_TRUE(store.save(fixed));
    node.reconfigure(fixed, 300, event);
    EXPECT_EQ(RelayState::Advertising, node.state());
    EXPECT_EQ("PNU1 t_ms=300 rna=7 ev=config_saved config=ok", lineOf(event, node.config().rna));
    EXPECT_TRUE(node.pollAdvertiser(300, out));
  }
}

// --- advertiser ---

TEST(RelayNode, AdvertisesItsRnaAboutEvery100MsAndSlowerDuringAnExchange) {
  RelayNode node;
  RelayConfig config = validConfig(7);
  UplinkEvent event;
  node.begin(&config, ConfigStatus::Ok, 0, event);
  EXPECT_EQ("PNU1 t_ms=0 rna=7 ev=boot config=ok state=1", lineOf(event, 7));
  std::vector<uint32_t> times;
  Outgoing out;
  for (uint32_t t = 0; t <= 10000; ++t) {
    if (node.pollAdvertiser(t, out)) {
      times.push_back(t);
      session::Packet p;
      ASSERT_EQ(session::DecodeError::None, session::decode(out.bytes, out.length, p));
      ASSERT_EQ(PacketType::Advertisement, p.header.type);
      EXPECT_EQ(7, p.header.source);
    }
  }
  ASSERT_GT(times.size(), 90u);
  std::set<uint32_t> periods;
  for (std::size_t i = 1; i < times.size(); ++i) {
    const uint32_t period = times[i] - times[i - 1];
    EXPECT_GE(period, kAdvertisePeriodMs - kAdvertiseJitterMs / 2);
    EXPECT_LT(period, kAdvertisePeriodMs + kAdvertiseJitterMs / 2);
    periods.insert(period);
  }
  EXPECT_GT(periods.size(), 4u) << "jittered";
  const double mean = (times.back() - times.front()) / double(times.size() - 1);
  EXPECT_NEAR(100.0, mean, 3.0);
  // The robot's data arrives: advertisements slow to one a second.
  session::RobotSession robot(kKey, 1);
  robot.store({1, {1, 2, 3, 4, 5}, 0});
  robot.beginExchange(7, 10001);
  ASSERT_TRUE(robot.poll(10001, out));
  Outgoing reply;
  node.onDetPacket(out.bytes, out.length, -60, 10001, reply, event);
  EXPECT_EQ(RelayState::Exchanging, node.state());
  int sent = 0;
  for (uint32_t t = 10200; t < 12900; ++t)
    sent += node.pollAdvertiser(t, out) ? 1 : 0;
  EXPECT_LE(sent, 3);
}

TEST(RelayNode, TwoNodesInStepDoNotCollideAtEveryAdvertisement) {
  RelayNode a;
  RelayNode b;
  RelayConfig ca = validConfig(1);
  RelayConfig cb = validConfig(2);
  UplinkEvent event;
  a.begin(&ca, ConfigStatus::Ok, 0, event);
  b.begin(&cb, ConfigStatus::Ok, 0, event);
  Outgoing out;
  std::vector<uint32_t> ta;
  std::vector<uint32_t> tb;
  for (uint32_t t = 0; t < 20000; ++t) {
    if (a.pollAdvertiser(t, out))
      ta.push_back(t);
    if (b.pollAdvertiser(t, out))
      tb.push_back(t);
  }
  int overlaps = 0;  // within 4 ms (an advertisement at 38.4 kbit/s)
  for (uint32_t x : ta)
    for (uint32_t y : tb)
      overlaps += (x > y ? x - y : y - x) < 4 ? 1 : 0;
  EXPECT_LT(overlaps, static_cast<int>(ta.size()) / 3);
}

// --- the exchange with the robot ---

struct Fixture {
  RelayNode node;
  RelayConfig config = validConfig(7);
  std::vector<std::string> lines;
  Fixture() {
    UplinkEvent event;
    node.begin(&config, ConfigStatus::Ok, 0, event);
  }
  bool deliver(const Outgoing& packet, uint32_t nowMs, Outgoing& reply) {
    UplinkEvent event;
    const bool hasReply = node.onDetPacket(packet.bytes, packet.length, -62, nowMs, reply, event);
    if (event.kind != UplinkKind::None)
      lines.push_back(lineOf(event, config.rna));
    return hasReply;
  }
};

TEST(RelayNode, AcknowledgesDataAnswersDoneAndLeavesServiceAfterTheTurn) {
  Fixture f;
  session::RobotSession robot(kKey, 3);
  ASSERT_TRUE(robot.store({5000, {7000, -20, 0, 1, 2}, 0}));
  robot.beginExchange(7, 100);
  Outgoing out;
  Outgoing reply;
  uint32_t t = 100;
  while (robot.state() != session::ExchangeState::CommandReceived && t < 2000) {
    if (robot.poll(t, out) && f.deliver(out, t, reply)) {
      robot.onPacket(reply.bytes, reply.length, -60, t);
    }
    t += 10;
  }
  ASSERT_EQ(session::ExchangeState::CommandReceived, robot.state());
  EXPECT_EQ(3, robot.command().phase);
  EXPECT_EQ(356, robot.command().pipeDiameterMm);
  EXPECT_EQ(RelayState::CommandSent, f.node.state());
  ASSERT_EQ(2u, f.lines.size());
  EXPECT_EQ(
      "PNU1 t_ms=100 rna=7 ev=data boot=3 seq=1 taken_ms=5000 s0_milli=7000 s1_milli=-20 "
      "s2_milli=0 s3_milli=1 s4_milli=2 flags=0 rssi_dbm=-62",
      f.lines[0]);
  EXPECT_EQ(
      "PNU1 t_ms=110 rna=7 ev=done boot=3 seq=2 delivered=1 held=0 counter=196610 "
      "rssi_dbm=-62",
      f.lines[1]);
  // Turning: still in service. Turned: out, and silent.
  robot.makeBeacon(session::RobotActivity::Turning, 7, 0, out);
  f.deliver(out, t, reply);
  EXPECT_EQ(RelayState::CommandSent, f.node.state());
  robot.makeBeacon(session::RobotActivity::Turned, 7, 40, out);
  f.deliver(out, t, reply);
  EXPECT_EQ(RelayState::OutOfService, f.node.state());
  EXPECT_EQ("PNU1 t_ms=" + std::to_string(t) + " rna=7 ev=out_of_service reason=turned",
            f.lines.back());
  for (uint32_t s = t; s < t + 1000; ++s)
    EXPECT_FALSE(f.node.pollAdvertiser(s, out));
  robot.finishExchange();
  robot.store({1, {0, 0, 0, 0, 0}, 0});
  robot.beginExchange(7, t);
  ASSERT_TRUE(robot.poll(t, out));
  EXPECT_FALSE(f.deliver(out, t, reply)) << "out of service: no ack";
  EXPECT_EQ(1, f.node.counters().ignored);
  // A failed robot's beacon still goes up.
  robot.makeBeacon(session::RobotActivity::Failed, 7, 1234, out);
  f.deliver(out, t, reply);
  EXPECT_NE(std::string::npos, f.lines.back().find("ev=beacon"));
  EXPECT_NE(std::string::npos, f.lines.back().find("activity=failed last_rna=7 distance_cm=1234"));
}

TEST(RelayNode, ABeaconFromTheNextNodeTakesItOutOfServiceAndBeforeTheCommandNothingDoes) {
  Fixture f;
  session::RobotSession robot(kKey, 3);
  Outgoing out;
  Outgoing reply;
  robot.makeBeacon(session::RobotActivity::Turned, 7, 0, out);
  f.deliver(out, 0, reply);
  EXPECT_EQ(RelayState::Advertising, f.node.state()) << "no command sent yet";
  robot.beginExchange(7, 0);
  ASSERT_TRUE(robot.poll(0, out));  // Done (no records)
  ASSERT_TRUE(f.deliver(out, 0, reply));
  robot.makeBeacon(session::RobotActivity::Moving, 8, 10, out);
  f.deliver(out, 5, reply);
  EXPECT_EQ(RelayState::OutOfService, f.node.state());
  EXPECT_NE(std::string::npos, f.lines.back().find("reason=passed_on"));
}

TEST(RelayNode, DataForAnotherNodeAndMalformedPacketsAreNotAcknowledged) {
  Fixture f;
  session::RobotSession robot(kKey, 3);
  robot.store({1, {0, 0, 0, 0, 0}, 0});
  robot.beginExchange(8, 0);
  Outgoing out;
  Outgoing reply;
  ASSERT_TRUE(robot.poll(0, out));
  EXPECT_FALSE(f.deliver(out, 0, reply));
  EXPECT_EQ(1, f.node.counters().notForThisNode);
  out.length = 5;
  EXPECT_FALSE(f.deliver(out, 0, reply));
  EXPECT_EQ("PNU1 t_ms=0 rna=7 ev=reject reason=too_short rssi_dbm=-62", f.lines.back());
}

TEST(RelayNode, ARepeatedRecordIsAcknowledgedAgainButUplinkedOnce) {
  Fixture f;
  session::RobotSession robot(kKey, 3);
  robot.store({9, {1, 2, 3, 4, 5}, 0});
  robot.beginExchange(7, 0);
  Outgoing data;
  ASSERT_TRUE(robot.poll(0, data));
  Outgoing firstAck;
  Outgoing secondAck;
  ASSERT_TRUE(f.deliver(data, 0, firstAck));    // this ack is lost on the way
  ASSERT_TRUE(f.deliver(data, 60, secondAck));  // the retry
  EXPECT_EQ(0, std::memcmp(firstAck.bytes, secondAck.bytes, firstAck.length));
  ASSERT_EQ(2u, f.lines.size());
  EXPECT_NE(std::string::npos, f.lines[0].find("ev=data boot=3 seq=1 "));
  EXPECT_EQ("PNU1 t_ms=60 rna=7 ev=dup boot=3 seq=1 rssi_dbm=-62", f.lines[1]);
  EXPECT_EQ(1, f.node.counters().delivered);
  EXPECT_EQ(1, f.node.counters().duplicates);
  EXPECT_EQ(2, f.node.counters().acksSent);
}

// The robot restarts under the node: its new boot number makes sequence 1 new again. Had it
// restarted with the same boot number (not kept in EEPROM), the node would take the new record
// for the old one: the reason the boot number must persist.
TEST(RelayNode, ARobotRebootUnderTheNodeIsNotADuplicate) {
  Fixture f;
  Outgoing out;
  Outgoing reply;
  for (uint16_t boot : {1, 2, 2}) {
    session::RobotSession robot(kKey, boot);
    robot.store({boot, {boot, 0, 0, 0, 0}, 0});
    robot.beginExchange(7, 0);
    ASSERT_TRUE(robot.poll(0, out));
    ASSERT_TRUE(f.deliver(out, 0, reply));
    EXPECT_EQ(session::SessionEvent::None, robot.onPacket(reply.bytes, reply.length, -60, 0));
    EXPECT_EQ(0, robot.heldRecords()) << "acknowledged";
  }
  ASSERT_EQ(3u, f.lines.size());
  EXPECT_NE(std::string::npos, f.lines[0].find("ev=data boot=1 seq=1 "));
  EXPECT_NE(std::string::npos, f.lines[1].find("ev=data boot=2 seq=1 "));
  EXPECT_NE(std::string::npos, f.lines[2].find("ev=dup boot=2 seq=1 "));
}

TEST(RobotSession, OnlyTheAckOfTheOutstandingRecordCounts) {
  session::RobotSession robot(kKey, 3);
  robot.store({9, {1, 2, 3, 4, 5}, 0});
  robot.beginExchange(7, 0);
  Outgoing data;
  ASSERT_TRUE(robot.poll(0, data));  // sequence 1 to node 7
  auto ack = [](uint16_t source, uint16_t boot, uint16_t sequence) {
    session::Packet p = session::makePacket(PacketType::Ack, source, 0, sequence);
    p.bootId = boot;
    Outgoing out;
    out.length = session::encode(p, out.bytes);
    return out;
  };
  const Outgoing wrong[] = {ack(8, 3, 1), ack(7, 2, 1), ack(7, 3, 2)};
  for (const Outgoing& a : wrong)
    robot.onPacket(a.bytes, a.length, -60, 5);
  EXPECT_EQ(3, robot.counters().staleAcks);
  EXPECT_EQ(1, robot.heldRecords());
  const Outgoing right = ack(7, 3, 1);
  robot.onPacket(right.bytes, right.length, -60, 5);
  EXPECT_EQ(0, robot.heldRecords());
  EXPECT_EQ(1, robot.counters().delivered);
  robot.onPacket(right.bytes, right.length, -60, 6);  // a late copy
  EXPECT_EQ(4, robot.counters().staleAcks);
  EXPECT_EQ(1, robot.counters().delivered);
}

// The robot keeps retrying: exactly kMaxAttempts transmissions of a record that is never
// acknowledged, then it is reported undelivered and still held; Done likewise, then CommandLost.
TEST(RobotSession, RetriesAreBoundedAndTheUndeliveredRecordIsKept) {
  session::RobotSession robot(kKey, 1);
  ASSERT_TRUE(robot.store({1, {1, 1, 1, 1, 1}, 0}));
  robot.beginExchange(7, 0);
  Outgoing out;
  int data = 0;
  int done = 0;
  uint32_t firstDoneMs = 0;
  for (uint32_t t = 0; t < 5000; ++t) {
    if (robot.poll(t, out)) {
      session::Packet p;
      ASSERT_EQ(session::DecodeError::None, session::decode(out.bytes, out.length, p));
      if (p.header.type == PacketType::Data) {
        ++data;
      } else {
        if (done == 0)
          firstDoneMs = t;
        ++done;
      }
    }
  }
  EXPECT_EQ(session::kMaxAttempts, data);
  EXPECT_EQ(session::kMaxAttempts, done);
  EXPECT_EQ(session::kMaxAttempts * session::kAckTimeoutMs, firstDoneMs);
  EXPECT_EQ(session::ExchangeState::CommandLost, robot.state());
  EXPECT_EQ(1, robot.counters().undelivered);
  EXPECT_EQ(1, robot.undeliveredInExchange());
  EXPECT_EQ(1, robot.heldRecords());
  EXPECT_EQ(session::kMaxAttempts - 1, robot.counters().retransmissions);
  EXPECT_EQ(1, robot.counters().commandsLost);
  // At the next relay node the record goes again, with its sequence number.
  robot.finishExchange();
  robot.beginExchange(8, 6000);
  ASSERT_TRUE(robot.poll(6000, out));
  session::Packet p;
  ASSERT_EQ(session::DecodeError::None, session::decode(out.bytes, out.length, p));
  EXPECT_EQ(PacketType::Data, p.header.type);
  EXPECT_EQ(1, p.header.sequence);
  EXPECT_EQ(8, p.header.destination);
}

TEST(RobotSession, AFullStoreRefusesAndCounts) {
  session::RobotSession robot(kKey, 1);
  for (int i = 0; i < session::kStoreCapacity; ++i)
    ASSERT_TRUE(robot.store({0, {}, 0}));
  EXPECT_FALSE(robot.store({0, {}, 0}));
  EXPECT_EQ(1, robot.counters().storeFull);
  EXPECT_EQ(session::kStoreCapacity, robot.heldRecords());
}

TEST(RobotSession, AdvertisementsReachTheCallerForgedCommandsDoNot) {
  session::RobotSession robot(kKey, 1);
  RelayNode rogue;
  RelayConfig config = validConfig(7);
  config.key.bytes[0] ^= 1;  // the rogue's guess
  UplinkEvent event;
  rogue.begin(&config, ConfigStatus::Ok, 0, event);
  Outgoing out;
  ASSERT_TRUE(rogue.pollAdvertiser(0, out));
  EXPECT_EQ(session::SessionEvent::Advertisement, robot.onPacket(out.bytes, out.length, -70, 0));
  EXPECT_EQ(7, robot.advertisedRna());
  EXPECT_EQ(-70, robot.advertisedRssiDbm());
  robot.beginExchange(7, 0);
  ASSERT_TRUE(robot.poll(0, out));  // Done
  Outgoing reply;
  ASSERT_TRUE(rogue.onDetPacket(out.bytes, out.length, -60, 0, reply, event));
  EXPECT_EQ(session::SessionEvent::None, robot.onPacket(reply.bytes, reply.length, -60, 0));
  EXPECT_EQ(session::ExchangeState::AwaitingCommand, robot.state());
  EXPECT_EQ(1, robot.commandCounters().altered);
}

// Exactly once over a lossy channel: 30 % loss each way, 10 % duplicated, delays of 1..40 ms
// (reordering), several relay nodes in turn, one robot reboot in the middle. Every record is
// uplinked exactly once or still held by the robot and reported undelivered.
// Returns (delivered, held) over 20 seeds.
std::pair<int, int> runLossyMissions(double lossRatio) {
  int totalDelivered = 0;
  int totalHeld = 0;
  int crossNode = 0;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::map<std::pair<int, int>, int> uplinked;  // (boot, record number) -> times
    std::map<std::pair<int, int>, int> perNode;   // (rna, record number) -> times
    std::map<int, std::pair<int, int>> identity;  // record number -> (boot, seq) uplinked
    std::set<std::pair<int, int>> identities;
    int stored = 0;
    int stillHeld = 0;
    for (uint16_t boot = 1; boot <= 2; ++boot) {  // boot 2: the robot restarted
      session::RobotSession robot(kKey, boot);
      for (uint16_t rna = 1; rna <= 4; ++rna) {
        RelayNode node;
        RelayConfig config = validConfig(rna);
        UplinkEvent event;
        node.begin(&config, ConfigStatus::Ok, 0, event);
        for (int i = 0; i < 3; ++i) {
          session::Measurement m = {0, {boot, rna, i, stored, 0}, 0};
          if (robot.store(m))
            ++stored;
        }
        struct InFlight {
          uint32_t atMs;
          Outgoing packet;
          bool toRelay;
        };
        std::vector<InFlight> air;
        auto send = [&](const Outgoing& p, uint32_t nowMs, bool toRelay) {
          if (uniform(random) < lossRatio)
            return;
          const int copies = uniform(random) < 0.1 ? 2 : 1;
          for (int c = 0; c < copies; ++c) {
            air.push_back({nowMs + 1 + static_cast<uint32_t>(random() % 40), p, toRelay});
          }
        };
        robot.beginExchange(rna, 0);
        for (uint32_t t = 0; t < 30000; ++t) {
          Outgoing out;
          if (t % 10 == 0 && robot.poll(t, out))
            send(out, t, true);
          for (std::size_t k = 0; k < air.size();) {
            if (air[k].atMs != t) {
              ++k;
              continue;
            }
            const InFlight packet = air[k];
            air.erase(air.begin() + static_cast<long>(k));
            if (packet.toRelay) {
              Outgoing reply;
              if (node.onDetPacket(packet.packet.bytes, packet.packet.length, -60, t, reply,
                                   event)) {
                send(reply, t, false);
              }
              if (event.kind == UplinkKind::Data) {
                const int record = event.record.values[3];
                ++uplinked[{event.record.values[0], record}];
                ++perNode[{rna, record}];
                const std::pair<int, int> id = {event.bootId, event.sequence};
                if (identity.count(record) == 0) {
                  identity[record] = id;
                  EXPECT_TRUE(identities.insert(id).second) << "two records, one (boot, seq)";
                }
                EXPECT_EQ(identity[record], id) << "a repeat carries the record's (boot, seq)";
              }
            } else {
              robot.onPacket(packet.packet.bytes, packet.packet.length, -60, t);
            }
          }
          const session::ExchangeState s = robot.state();
          if (air.empty() && (s == session::ExchangeState::CommandReceived ||
                              s == session::ExchangeState::CommandLost)) {
            break;
          }
        }
        robot.finishExchange();
      }
      stillHeld += robot.heldRecords();
    }
    int delivered = 0;
    for (const auto& entry : perNode) {
      EXPECT_EQ(1, entry.second) << "seed " << seed << " record " << entry.first.second
                                 << " uplinked twice by node " << entry.first.first;
    }
    for (const auto& entry : uplinked) {
      crossNode += entry.second - 1;  // uplinked by two nodes: the base station's (boot, seq)
      ++delivered;
    }
    // A record the robot still holds was reported undelivered; the rest arrived exactly once.
    // (A held record may also have arrived with every ack lost: the uplink's boot/seq tells.)
    EXPECT_GE(delivered + stillHeld, stored) << "seed " << seed;
    EXPECT_LE(delivered, stored);
    EXPECT_EQ(24, stored);
    totalDelivered += delivered;
    totalHeld += stillHeld;
  }
  std::printf(
      "exactly-once at %.0f %% loss: 20 seeds x 24 records: delivered %d, held %d, "
      "repeated by a second node %d\n",
      100.0 * lossRatio, totalDelivered, totalHeld, crossNode);
  if (lossRatio <= 0.3) {
    EXPECT_EQ(0, crossNode);
  }
  return {totalDelivered, totalHeld};
}

TEST(Session, ExactlyOnceOverALossyDuplicatingReorderingChannel) {
  const std::pair<int, int> result = runLossyMissions(0.3);
  EXPECT_GE(result.first, 20 * 24 * 99 / 100);
}

// At 80 % loss many records run out of attempts: they stay held and counted, none is lost.
TEST(Session, AtHeavyLossUndeliveredRecordsAreHeldNotLost) {
  const std::pair<int, int> result = runLossyMissions(0.8);
  EXPECT_GT(result.second, 0);
  EXPECT_GT(result.first, 0);
}

// --- console ---

ConsoleAction run(const char* text, RelayConfig& draft, std::string& reply) {
  char line[64];
  std::snprintf(line, sizeof line, "%s", text);
  char out[160];
  common::TextBuffer buffer(out, sizeof out);
  const ConsoleAction action = runConsoleCommand(line, draft, buffer);
  reply = buffer.text();
  return action;
}

TEST(RelayConsole, EditsShowsAndSaves) {
  RelayConfig draft = {};
  std::string reply;
  EXPECT_EQ(ConsoleAction::Edited, run("relay rna 12", draft, reply));
  EXPECT_EQ(12, draft.rna);
  EXPECT_EQ(ConsoleAction::Edited, run("relay cmd turn 90 -90 356 12", draft, reply));
  EXPECT_EQ(3, draft.command.phase);
  EXPECT_EQ(-90, draft.command.turnAzimuthDeg);
  EXPECT_EQ(
      "ok relay rna=12 phase=3 speed_mmps=0 angle_deg=90 azimuth_deg=-90 diameter_mm=356 "
      "radius_eighth_d=12 check=key_not_set",
      reply);
  EXPECT_EQ(ConsoleAction::None, run("relay save", draft, reply));
  EXPECT_EQ("error: not saved: key_not_set", reply);
  EXPECT_EQ(ConsoleAction::Edited, run("relay key 1032547698BADCFE0123456789abcdef", draft, reply));
  EXPECT_EQ("ok key set", reply);
  EXPECT_EQ(0, std::memcmp(kKey.bytes, draft.key.bytes, 16));
  EXPECT_EQ(ConsoleAction::Save, run("relay save", draft, reply));
  EXPECT_TRUE(draft.isInServiceAtBoot);
  EXPECT_EQ(ConsoleAction::Show, run("relay", draft, reply));
  EXPECT_EQ(std::string::npos, reply.find("1032")) << "the key is never printed";
  EXPECT_EQ(ConsoleAction::Edited, run("relay cmd track -200", draft, reply));
  EXPECT_EQ(1, draft.command.phase);
  EXPECT_EQ(-200, draft.command.speedMmps);
  EXPECT_EQ(ConsoleAction::Edited, run("relay cmd hold", draft, reply));
  EXPECT_EQ(2, draft.command.phase);
  EXPECT_EQ(ConsoleAction::ServiceOff, run("relay service off", draft, reply));
  EXPECT_EQ(ConsoleAction::ServiceOn, run("relay service on", draft, reply));
}

TEST(RelayConsole, BadInputIsRefusedAndLeavesTheDraft) {
  const RelayConfig original = validConfig(7);
  const char* bad[][2] = {
      {"", "error: unknown command ''"},
      {"motion hold", "error: unknown command 'motion'"},
      {"relay rna 0", "error: rna 0 is outside 1..65534"},
      {"relay rna 65535", "error: rna 65535 is outside 1..65534"},
      {"relay rna 12x", "error: rna '12x' is not an integer"},
      {"relay rna -", "error: rna '-' is not an integer"},
      {"relay rna 1234567", "error: rna '1234567' is not an integer"},
      {"relay rna", "error: usage: relay rna <1..65534>"},
      {"relay cmd", "error: usage: relay cmd"},
      {"relay cmd spin", "error: unknown command kind 'spin'"},
      {"relay cmd track 1501", "error: speed 1501 is outside -1500..1500"},
      {"relay cmd track", "error: usage: relay cmd track"},
      {"relay cmd turn 0 0 356 12", "error: angle 0 is outside 1..180"},
      {"relay cmd turn 90 181 356 12", "error: azimuth 181 is outside -180..180"},
      {"relay cmd turn 90 0 199 12", "error: diameter 199 is outside 200..600"},
      {"relay cmd turn 90 0 356 3", "error: radius 3 is outside 4..63"},
      {"relay cmd turn 90 0 356", "error: usage: relay cmd turn"},
      {"relay cmd turn 90 0 356 12 1", "error: usage: relay cmd"},
      {"relay key 1032", "error: a key is exactly 32 hex digits"},
      {"relay key 1032547698BADCFE0123456789abcdeg", "error: a key is exactly 32 hex digits"},
      {"relay key 1032547698BADCFE0123456789abcdef0", "error: a key is exactly 32 hex digits"},
      {"relay service maybe", "error: usage: relay service on|off"},
      {"relay save now", "error: usage: relay save"},
      {"relay frobnicate", "error: unknown relay command 'frobnicate'"},
  };
  for (const auto& c : bad) {
    RelayConfig draft = original;
    std::string reply;
    EXPECT_EQ(ConsoleAction::None, run(c[0], draft, reply)) << c[0];
    EXPECT_EQ(0u, reply.find(c[1])) << c[0] << " -> " << reply;
    EXPECT_EQ(0, std::memcmp(&draft, &original, sizeof draft)) << c[0];
  }
}

// --- uplink ---

TEST(Uplink, EveryKindHasItsLine) {
  UplinkEvent e = {};
  e.nowMs = 42;
  e.rssiDbm = -71;
  e.bootId = 2;
  e.sequence = 9;
  e.kind = UplinkKind::None;
  EXPECT_EQ("", lineOf(e, 5));
  e.kind = UplinkKind::Duplicate;
  EXPECT_EQ("PNU1 t_ms=42 rna=5 ev=dup boot=2 seq=9 rssi_dbm=-71", lineOf(e, 5));
  e.kind = UplinkKind::StaleBoot;
  EXPECT_EQ("PNU1 t_ms=42 rna=5 ev=stale_boot boot=2 seq=9 rssi_dbm=-71", lineOf(e, 5));
  e.kind = UplinkKind::InService;
  e.serviceReason = ServiceReason::Console;
  EXPECT_EQ("PNU1 t_ms=42 rna=5 ev=in_service reason=console", lineOf(e, 5));
  e.kind = UplinkKind::ConfigSaved;
  e.configStatus = ConfigStatus::Ok;
  EXPECT_EQ("PNU1 t_ms=42 rna=5 ev=config_saved config=ok", lineOf(e, 5));
  e.kind = UplinkKind::Rejected;
  e.reason = session::DecodeError::BadAddress;
  EXPECT_EQ("PNU1 t_ms=42 rna=5 ev=reject reason=bad_address rssi_dbm=-71", lineOf(e, 5));
  // The longest line fits the documented capacity.
  e.kind = UplinkKind::Data;
  e.nowMs = 4294967295u;
  e.bootId = 65535;
  e.sequence = 65535;
  e.record = {4294967295u,
              {-2147483647 - 1, -2147483647 - 1, -2147483647 - 1, -2147483647 - 1, -2147483647 - 1},
              31};
  e.rssiDbm = -128;
  const std::string longest = lineOf(e, 65534);
  EXPECT_EQ(207u, longest.size()) << longest;
  EXPECT_LT(longest.size(), static_cast<std::size_t>(kUplinkLineCapacity));
}

}  // namespace
}  // namespace relay
