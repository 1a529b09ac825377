// tests/unit/apps/session/session_test.cpp — the radio session: Speck64/128 and CMAC, the packet
// codec and its rejections, the duplicate filter, the command verifier, the robot's sender.
// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "apps/session/boot_counter.hpp"
#include "apps/session/command_auth.hpp"
#include "apps/session/duplicate_filter.hpp"
#include "apps/session/robot_session.hpp"
#include "apps/session/speck_cmac.hpp"
#include "apps/session/wire.hpp"

namespace session {
namespace {

// The implementation guide's byte form of the Speck paper's Speck64/128 vector: key words
// 1b1a1918 13121110 0b0a0908 03020100, plaintext 3b726574 7475432d, ciphertext 8c6fa548 454e028b.
const Key kGuideKey = {{0x00, 0x01, 0x02, 0x03, 0x08, 0x09, 0x0a, 0x0b, 0x10, 0x11, 0x12, 0x13,
                        0x18, 0x19, 0x1a, 0x1b}};

TEST(Speck, PublishedVector) {
  uint8_t block[8] = {0x2d, 0x43, 0x75, 0x74, 0x74, 0x65, 0x72, 0x3b};
  speckEncrypt(kGuideKey, block);
  const uint8_t expected[8] = {0x8b, 0x02, 0x4e, 0x45, 0x48, 0xa5, 0x6f, 0x8c};
  EXPECT_EQ(0, std::memcmp(block, expected, 8));
}

// SP 800-38B written out again the long way (64-bit integers, whole padded message), to check
// the byte-wise implementation's subkeys, padding and chaining.
uint64_t toWord(const uint8_t* b) {
  uint64_t w = 0;
  for (int i = 0; i < 8; ++i)
    w = (w << 8) | b[i];
  return w;
}
void fromWord(uint64_t w, uint8_t* b) {
  for (int i = 7; i >= 0; --i, w >>= 8)
    b[i] = static_cast<uint8_t>(w);
}
uint64_t encryptWord(const Key& key, uint64_t w) {
  uint8_t b[8];
  fromWord(w, b);
  speckEncrypt(key, b);
  return toWord(b);
}
uint64_t doubled(uint64_t w) { return (w << 1) ^ ((w >> 63) != 0 ? 0x1B : 0); }
uint64_t referenceCmac(const Key& key, const std::vector<uint8_t>& message) {
  const uint64_t k1 = doubled(encryptWord(key, 0));
  const uint64_t k2 = doubled(k1);
  std::vector<uint8_t> m = message;
  const bool complete = !m.empty() && m.size() % 8 == 0;
  if (!complete) {
    m.push_back(0x80);
    while (m.size() % 8 != 0)
      m.push_back(0);
  }
  uint64_t c = 0;
  for (std::size_t i = 0; i < m.size(); i += 8) {
    uint64_t block = toWord(&m[i]);
    if (i + 8 == m.size())
      block ^= complete ? k1 : k2;
    c = encryptWord(key, c ^ block);
  }
  return c;
}

TEST(Cmac, MatchesTheStandardWrittenOutForEveryLength) {
  std::mt19937 random(7);
  for (int length = 0; length <= 40; ++length) {
    std::vector<uint8_t> message(length);
    for (auto& b : message)
      b = static_cast<uint8_t>(random());
    uint8_t tag[8];
    cmac(kGuideKey, message.data(), static_cast<uint8_t>(length), tag);
    EXPECT_EQ(referenceCmac(kGuideKey, message), toWord(tag)) << "length " << length;
  }
}

TEST(Cmac, TheExpandedKeyGivesTheSameBlocksAndTags) {
  const CmacKey expanded(kGuideKey);
  uint8_t block[8] = {0x2d, 0x43, 0x75, 0x74, 0x74, 0x65, 0x72, 0x3b};
  expanded.encrypt(block);
  const uint8_t expected[8] = {0x8b, 0x02, 0x4e, 0x45, 0x48, 0xa5, 0x6f, 0x8c};
  EXPECT_EQ(0, std::memcmp(block, expected, 8));
  std::mt19937 random(11);
  for (int length = 0; length <= 40; ++length) {
    std::vector<uint8_t> message(length);
    for (auto& b : message)
      b = static_cast<uint8_t>(random());
    uint8_t tag[8];
    expanded.mac(message.data(), static_cast<uint8_t>(length), tag);
    EXPECT_EQ(referenceCmac(kGuideKey, message), toWord(tag)) << "length " << length;
  }
}

TEST(Cmac, EveryMessageBitAndKeyBitChangesTheTag) {
  uint8_t message[20] = {};
  uint8_t base[8];
  cmac(kGuideKey, message, 20, base);
  for (int bit = 0; bit < 160; ++bit) {
    message[bit / 8] ^= static_cast<uint8_t>(1 << (bit % 8));
    uint8_t tag[8];
    cmac(kGuideKey, message, 20, tag);
    EXPECT_FALSE(isSameTag(tag, base)) << bit;
    message[bit / 8] ^= static_cast<uint8_t>(1 << (bit % 8));
  }
  for (int bit = 0; bit < 128; ++bit) {
    Key key = kGuideKey;
    key.bytes[bit / 8] ^= static_cast<uint8_t>(1 << (bit % 8));
    uint8_t tag[8];
    cmac(key, message, 20, tag);
    EXPECT_FALSE(isSameTag(tag, base)) << bit;
  }
}

// --- codec ---

Packet sampleOf(PacketType type) {
  switch (type) {
    case PacketType::Advertisement:
      return makePacket(type, 7, kBroadcastAddress, 3);
    case PacketType::Data: {
      Packet p = makePacket(type, kRobotAddress, 7, 11);
      p.bootId = 5;
      p.record = {123456u, {1, -2, 300000, -400000, 2147483647}, 0x11};
      return p;
    }
    case PacketType::Ack: {
      Packet p = makePacket(type, 7, kRobotAddress, 11);
      p.bootId = 5;
      return p;
    }
    case PacketType::Done: {
      Packet p = makePacket(type, kRobotAddress, 7, 12);
      p.bootId = 5;
      p.delivered = 3;
      p.undelivered = 1;
      return p;
    }
    case PacketType::Command: {
      Packet p = makePacket(type, 7, kRobotAddress, 12);
      p.counter = challengeOf(5, 12);
      p.command = {3, -120, 90, -90, 356, 12};
      for (uint8_t i = 0; i < kTagBytes; ++i)
        p.tag[i] = static_cast<uint8_t>(i * 17);
      return p;
    }
    case PacketType::Beacon: {
      Packet p = makePacket(type, kRobotAddress, kBroadcastAddress, 13);
      p.bootId = 5;
      p.activity = RobotActivity::Turned;
      p.lastRna = 7;
      p.distanceCm = 4321;
      return p;
    }
  }
  return {};
}

const PacketType kTypes[] = {PacketType::Advertisement, PacketType::Data,    PacketType::Ack,
                             PacketType::Done,          PacketType::Command, PacketType::Beacon};
const uint8_t kLengths[] = {kAdvertisementBytes, kDataBytes,    kAckBytes,
                            kDoneBytes,          kCommandBytes, kBeaconBytes};

TEST(Codec, EveryTypeRoundTripsAtItsLength) {
  for (int i = 0; i < 6; ++i) {
    const Packet in = sampleOf(kTypes[i]);
    uint8_t bytes[kMaxPacketBytes];
    const uint8_t length = encode(in, bytes);
    ASSERT_EQ(kLengths[i], length) << i;
    EXPECT_EQ((kWireVersion << 4) | static_cast<int>(kTypes[i]), bytes[0]);
    Packet out;
    ASSERT_EQ(DecodeError::None, decode(bytes, length, out)) << i;
    uint8_t again[kMaxPacketBytes];
    ASSERT_EQ(length, encode(out, again));
    EXPECT_EQ(0, std::memcmp(bytes, again, length)) << i;
  }
  EXPECT_LE(kMaxPacketBytes, 125);  // the CC1200 link MTU (drivers/cc1200/README.md)
}

TEST(Codec, RejectsTooShortBadVersionUnknownType) {
  uint8_t bytes[kMaxPacketBytes];
  const uint8_t length = encode(sampleOf(PacketType::Ack), bytes);
  Packet out;
  for (uint8_t n = 0; n < kHeaderBytes; ++n) {
    EXPECT_EQ(DecodeError::TooShort, decode(bytes, n, out)) << int(n);
  }
  bytes[0] = 0x23;  // version 2
  EXPECT_EQ(DecodeError::BadVersion, decode(bytes, length, out));
  bytes[0] = 0x03;  // version 0
  EXPECT_EQ(DecodeError::BadVersion, decode(bytes, length, out));
  for (uint8_t type : {0, 7, 8, 15}) {
    bytes[0] = static_cast<uint8_t>(0x10 | type);
    EXPECT_EQ(DecodeError::UnknownType, decode(bytes, length, out)) << int(type);
  }
}

TEST(Codec, RejectsEveryLengthButTheExactOne) {
  for (int i = 0; i < 6; ++i) {
    uint8_t bytes[kMaxPacketBytes + 8] = {};
    encode(sampleOf(kTypes[i]), bytes);
    for (int length = kHeaderBytes; length <= kMaxPacketBytes + 8; ++length) {
      Packet out;
      const DecodeError error = decode(bytes, static_cast<uint8_t>(length), out);
      if (length == kLengths[i]) {
        EXPECT_EQ(DecodeError::None, error);
      } else {
        EXPECT_EQ(DecodeError::WrongLength, error) << i << " " << length;
      }
    }
  }
}

TEST(Codec, RejectsAddressesNotAllowedForTheType) {
  const uint16_t wrongSources[][3] = {
      {kRobotAddress, kBroadcastAddress, kBroadcastAddress},  // advertisement
      {7, kBroadcastAddress, 9},                              // data
      {kRobotAddress, kBroadcastAddress, kBroadcastAddress},  // ack
      {7, kBroadcastAddress, 9},                              // done
      {kRobotAddress, kBroadcastAddress, kBroadcastAddress},  // command
      {7, kBroadcastAddress, 1},                              // beacon
  };
  const uint16_t wrongDestinations[][2] = {
      {kRobotAddress, 9},     {kRobotAddress, kBroadcastAddress},
      {kBroadcastAddress, 9}, {kRobotAddress, kBroadcastAddress},
      {kBroadcastAddress, 9}, {kRobotAddress, 7}};
  for (int i = 0; i < 6; ++i) {
    Packet good = sampleOf(kTypes[i]);
    uint8_t bytes[kMaxPacketBytes];
    const uint8_t length = encode(good, bytes);
    for (uint16_t source : wrongSources[i]) {
      uint8_t bad[kMaxPacketBytes];
      std::memcpy(bad, bytes, length);
      bad[1] = static_cast<uint8_t>(source);
      bad[2] = static_cast<uint8_t>(source >> 8);
      Packet out;
      EXPECT_EQ(DecodeError::BadAddress, decode(bad, length, out)) << i << " src " << source;
      Packet p = good;
      p.header.source = source;
      EXPECT_EQ(0, encode(p, bad)) << "never sent";
    }
    for (uint16_t destination : wrongDestinations[i]) {
      uint8_t bad[kMaxPacketBytes];
      std::memcpy(bad, bytes, length);
      bad[3] = static_cast<uint8_t>(destination);
      bad[4] = static_cast<uint8_t>(destination >> 8);
      Packet out;
      EXPECT_EQ(DecodeError::BadAddress, decode(bad, length, out)) << i << " dst " << destination;
    }
  }
}

// Changes one field of an encoded packet and expects FieldRange.
void expectFieldRange(PacketType type, int offset, std::vector<uint8_t> value, const char* what) {
  uint8_t bytes[kMaxPacketBytes + 16] = {};
  const uint8_t length = encode(sampleOf(type), bytes);
  ASSERT_LE(offset + value.size(), length);
  for (std::size_t i = 0; i < value.size(); ++i)
    bytes[offset + i] = value[i];
  Packet out;
  EXPECT_EQ(DecodeError::FieldRange, decode(bytes, length, out)) << what;
}

TEST(Codec, RejectsFieldsOutOfRange) {
  expectFieldRange(PacketType::Data, kDataBytes - 1, {0x20}, "data flags beyond five sensors");
  const int body = kHeaderBytes + 4;
  expectFieldRange(PacketType::Command, body, {4}, "phase 4");
  expectFieldRange(PacketType::Command, body + 1, {0xDD, 0x05}, "speed 1501");
  expectFieldRange(PacketType::Command, body + 1, {0x23, 0xFA}, "speed -1501");
  expectFieldRange(PacketType::Command, body + 3, {181}, "angle 181");
  expectFieldRange(PacketType::Command, body + 4, {181, 0}, "azimuth 181");
  expectFieldRange(PacketType::Command, body + 4, {0x4B, 0xFF}, "azimuth -181");
  expectFieldRange(PacketType::Command, body + 6, {0x00, 0x04}, "diameter 1024");
  expectFieldRange(PacketType::Command, body + 8, {64}, "radius 64");
  expectFieldRange(PacketType::Beacon, kHeaderBytes + 2, {5}, "activity 5");
  expectFieldRange(PacketType::Beacon, kHeaderBytes + 3, {0xFF, 0xFF}, "last RNA broadcast");
}

TEST(Codec, CountersCountEachReason) {
  DecodeCounters counters = {};
  counters.count(DecodeError::TooShort);
  counters.count(DecodeError::FieldRange);
  counters.count(DecodeError::FieldRange);
  EXPECT_EQ(1, counters.byReason[static_cast<int>(DecodeError::TooShort)]);
  EXPECT_EQ(2, counters.byReason[static_cast<int>(DecodeError::FieldRange)]);
  EXPECT_EQ(3, counters.total());
}

// --- duplicate filter ---

TEST(DuplicateFilter, DropsRepeatsAcceptsReordered) {
  DuplicateFilter filter;
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 10));
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(1, 10));
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 12));
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 11));  // reordered
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(1, 11));
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(1, 12));
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 12 + 31));
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(1, 12));  // last bit of the window
  EXPECT_EQ(DuplicateVerdict::TooOld, filter.accept(1, 11));
}

TEST(DuplicateFilter, SequenceWrapsWithoutFalseDuplicates) {
  DuplicateFilter filter;
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 0xFFFE));
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 0xFFFF));
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 0));
  EXPECT_EQ(DuplicateVerdict::New, filter.accept(1, 1));
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(1, 0xFFFF));
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(1, 0));
}

TEST(DuplicateFilter, RobotRebootStartsAFreshWindow) {
  DuplicateFilter filter;
  for (uint16_t seq = 1; seq <= 5; ++seq)
    EXPECT_EQ(DuplicateVerdict::New, filter.accept(3, seq));
  // Restarted: boot 4 counts from 1 again; without the boot number these would be duplicates.
  for (uint16_t seq = 1; seq <= 5; ++seq)
    EXPECT_EQ(DuplicateVerdict::New, filter.accept(4, seq));
  EXPECT_EQ(DuplicateVerdict::Duplicate, filter.accept(4, 5));
  EXPECT_EQ(DuplicateVerdict::StaleBoot, filter.accept(3, 6));  // a late packet of boot 3
}

// --- command verifier ---

const Key kKey = {{0x10, 0x32, 0x54, 0x76, 0x98, 0xba, 0xdc, 0xfe, 0x01, 0x23, 0x45, 0x67, 0x89,
                   0xab, 0xcd, 0xef}};

Packet signedCommand(uint16_t rna, uint32_t counter, const Key& key = kKey) {
  Packet p = makePacket(PacketType::Command, rna, kRobotAddress, static_cast<uint16_t>(counter));
  p.counter = counter;
  p.command = {3, 0, 90, 90, 356, 12};
  uint8_t bytes[kMaxPacketBytes];
  EXPECT_EQ(kCommandBytes, encodeSignedCommand(key, p, bytes));
  Packet decoded;
  EXPECT_EQ(DecodeError::None, decode(bytes, kCommandBytes, decoded));
  return decoded;
}

TEST(CommandVerifier, AcceptsTheAnswerToItsChallengeOnce) {
  CommandVerifier verifier(kKey, 2);
  verifier.expect(7, challengeOf(2, 5));
  const Packet command = signedCommand(7, challengeOf(2, 5));
  EXPECT_TRUE(hasValidTag(kKey, command));
  EXPECT_EQ(CommandVerdict::Accepted, verifier.verify(command));
  EXPECT_EQ(CommandVerdict::Duplicate, verifier.verify(command));
  EXPECT_EQ(1, verifier.counters().accepted);
  EXPECT_EQ(1, verifier.counters().duplicates);
  EXPECT_EQ(0, verifier.counters().refused());
}

TEST(CommandVerifier, RefusesForgedAlteredReplayedUnsolicitedAndCountsEach) {
  CommandVerifier verifier(kKey, 2);
  verifier.expect(7, challengeOf(2, 5));
  // Forged: another key (the rogue does not know it), or random tag.
  Packet forged = signedCommand(7, challengeOf(2, 9), Key{{1, 2, 3}});
  EXPECT_EQ(CommandVerdict::Forged, verifier.verify(forged));
  // Altered: the right answer with the turn's azimuth changed in flight.
  Packet altered = signedCommand(7, challengeOf(2, 5));
  altered.command.turnAzimuthDeg = -90;
  EXPECT_EQ(CommandVerdict::Altered, verifier.verify(altered));
  Packet tagFlipped = signedCommand(7, challengeOf(2, 5));
  tagFlipped.tag[7] ^= 1;
  EXPECT_EQ(CommandVerdict::Altered, verifier.verify(tagFlipped));
  // Unsolicited: a genuine command of another node, or for a future challenge.
  EXPECT_EQ(CommandVerdict::Unsolicited, verifier.verify(signedCommand(8, challengeOf(2, 5))));
  EXPECT_EQ(CommandVerdict::Unsolicited, verifier.verify(signedCommand(7, challengeOf(2, 6))));
  EXPECT_EQ(CommandVerdict::Accepted, verifier.verify(signedCommand(7, challengeOf(2, 5))));
  // Replayed: genuine commands recorded earlier in this boot and in an earlier boot.
  verifier.expect(9, challengeOf(2, 20));
  EXPECT_EQ(CommandVerdict::Replayed, verifier.verify(signedCommand(7, challengeOf(2, 4))));
  EXPECT_EQ(CommandVerdict::Replayed, verifier.verify(signedCommand(9, challengeOf(1, 20))));
  const Packet earlierAnswer = signedCommand(7, challengeOf(2, 5));
  Packet differentBody = earlierAnswer;  // same counter, re-signed with another body
  differentBody.command.phase = 1;
  uint8_t bytes[kMaxPacketBytes];
  encodeSignedCommand(kKey, differentBody, bytes);
  EXPECT_EQ(CommandVerdict::Replayed, verifier.verify(differentBody));
  const CommandCounters& c = verifier.counters();
  EXPECT_EQ(1, c.forged);
  EXPECT_EQ(2, c.altered);
  EXPECT_EQ(2, c.unsolicited);
  EXPECT_EQ(3, c.replayed);
  EXPECT_EQ(8, c.refused());
}

TEST(CommandVerifier, AfterARebootTheOldBootsCommandsAreReplays) {
  CommandVerifier before(kKey, 4);
  before.expect(7, challengeOf(4, 3));
  const Packet recorded = signedCommand(7, challengeOf(4, 3));
  EXPECT_EQ(CommandVerdict::Accepted, before.verify(recorded));
  CommandVerifier after(kKey, 5);  // rebooted, boot number incremented
  EXPECT_EQ(CommandVerdict::Replayed, after.verify(recorded));
  after.expect(7, challengeOf(5, 3));
  EXPECT_EQ(CommandVerdict::Replayed, after.verify(recorded));
}

// --- boot counter ---

TEST(BootCounter, Crc16IsCcittFalse) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(0x29B1, crc16Ccitt(check, 9));
}

struct RamEeprom {
  std::vector<uint8_t> bytes = std::vector<uint8_t>(64, 0xFF);
  bool isRefusing = false;
  bool read(uint16_t address, uint8_t* out, uint16_t length) {
    if (isRefusing || address + length > bytes.size())
      return false;
    std::memcpy(out, &bytes[address], length);
    return true;
  }
  bool update(uint16_t address, const uint8_t* data, uint16_t length) {
    if (isRefusing || address + length > bytes.size())
      return false;
    std::memcpy(&bytes[address], data, length);
    return true;
  }
};

TEST(BootCounter, CountsUpOverRestartsAlternatingSlots) {
  RamEeprom eeprom;
  uint16_t boot = 0;
  {
    BootCounter<RamEeprom> counter(eeprom, 8);
    EXPECT_EQ(BootCounterStatus::FirstBoot, counter.advance(boot));
    EXPECT_EQ(1, boot);
  }
  for (uint16_t expected = 2; expected <= 5; ++expected) {
    BootCounter<RamEeprom> counter(eeprom, 8);  // a restart: a fresh object over the same EEPROM
    EXPECT_EQ(BootCounterStatus::Advanced, counter.advance(boot));
    EXPECT_EQ(expected, boot);
  }
  EXPECT_EQ('B', eeprom.bytes[8]);
  EXPECT_EQ('B', eeprom.bytes[14]);
  // The two slots hold the last two numbers: the previous one survives a cut-short write.
  const int slot0 = eeprom.bytes[10] | (eeprom.bytes[11] << 8);
  const int slot1 = eeprom.bytes[16] | (eeprom.bytes[17] << 8);
  EXPECT_EQ(9, slot0 + slot1);
  EXPECT_EQ(1, std::abs(slot0 - slot1));
  EXPECT_EQ(0xFF, eeprom.bytes[7]) << "nothing outside its two slots";
  EXPECT_EQ(0xFF, eeprom.bytes[20]);
}

TEST(BootCounter, AWriteCutShortKeepsThePreviousNumber) {
  RamEeprom eeprom;
  uint16_t boot = 0;
  for (int i = 0; i < 3; ++i)
    BootCounter<RamEeprom>(eeprom, 0).advance(boot);
  ASSERT_EQ(3, boot);           // slot 0 holds 3, slot 1 holds 2: the next write goes to slot 1
  eeprom.bytes[6 + 2] ^= 0x55;  // slot 1 torn mid-write
  EXPECT_EQ(BootCounterStatus::Advanced, BootCounter<RamEeprom>(eeprom, 0).advance(boot));
  EXPECT_EQ(4, boot);
  EXPECT_EQ(BootCounterStatus::Advanced, BootCounter<RamEeprom>(eeprom, 0).advance(boot));
  EXPECT_EQ(5, boot);
}

TEST(BootCounter, WrapsInSerialOrder) {
  RamEeprom eeprom;
  uint16_t boot = 0;
  BootCounter<RamEeprom>(eeprom, 0).advance(boot);  // 1 in slot 0
  eeprom.bytes[2] = 0xFE;
  eeprom.bytes[3] = 0xFF;  // slot 0 says 65534
  const uint16_t crc = crc16Ccitt(eeprom.bytes.data(), 4);
  eeprom.bytes[4] = static_cast<uint8_t>(crc);
  eeprom.bytes[5] = static_cast<uint8_t>(crc >> 8);
  BootCounter<RamEeprom>(eeprom, 0).advance(boot);
  EXPECT_EQ(65535, boot);
  BootCounter<RamEeprom>(eeprom, 0).advance(boot);
  EXPECT_EQ(0, boot);
  BootCounter<RamEeprom>(eeprom, 0).advance(boot);
  EXPECT_EQ(1, boot) << "0 is newer than 65535";
}

TEST(BootCounter, BothSlotsDamagedOrStorageRefusingIsReported) {
  RamEeprom eeprom;
  uint16_t boot = 0;
  BootCounter<RamEeprom>(eeprom, 0).advance(boot);
  BootCounter<RamEeprom>(eeprom, 0).advance(boot);
  eeprom.bytes[0] ^= 1;
  eeprom.bytes[6] ^= 1;
  EXPECT_EQ(BootCounterStatus::Lost, BootCounter<RamEeprom>(eeprom, 0).advance(boot));
  EXPECT_EQ(1, boot);
  eeprom.isRefusing = true;
  boot = 77;
  EXPECT_EQ(BootCounterStatus::StorageError, BootCounter<RamEeprom>(eeprom, 0).advance(boot));
  EXPECT_EQ(77, boot) << "unchanged";
}

}  // namespace
}  // namespace session
