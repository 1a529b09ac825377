// tests/unit/hil/slcan_test.cpp — the SLCAN line parser and formatter of drivers/link: table-driven
// good and malformed lines, the counting of bad lines, the replies, a round trip of every id.
// SPDX-License-Identifier: Apache-2.0
#include "link/slcan.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "link/codec.hpp"

namespace {

namespace protocol = hil::protocol;
namespace slcan = hil::protocol::slcan;
using slcan::LineError;
using slcan::LineKind;

// Feeds `text` and returns the kinds of the lines it completed.
std::vector<LineKind> feedAll(slcan::Parser& parser, const std::string& text) {
  std::vector<LineKind> kinds;
  for (const char c : text) {
    const LineKind kind = parser.feed(static_cast<uint8_t>(c));
    if (kind != LineKind::None) {
      kinds.push_back(kind);
    }
  }
  return kinds;
}

struct LineCase {
  const char* line;  // without the CR
  LineKind kind;
  LineError error;
};

const LineCase kLineCases[] = {
    {"O", LineKind::Open, LineError::None},
    {"C", LineKind::Close, LineError::None},
    {"S6", LineKind::Setup, LineError::None},
    {"S8", LineKind::Setup, LineError::None},
    {"s031C", LineKind::Setup, LineError::None},
    {"Z0", LineKind::Setup, LineError::None},
    {"M00000000", LineKind::Setup, LineError::None},
    {"mFFFFFFFF", LineKind::Setup, LineError::None},
    {"V", LineKind::Version, LineError::None},
    {"N", LineKind::SerialNumber, LineError::None},
    {"F", LineKind::Status, LineError::None},
    {"t0100", LineKind::Frame, LineError::None},
    {"t7FF80102030405060708", LineKind::Frame, LineError::None},
    {"t3a11ff", LineKind::Frame, LineError::None},  // lower case is parsed
    // malformed
    {"", LineKind::BadLine, LineError::Empty},
    {"X", LineKind::BadLine, LineError::UnknownCommand},
    {"S9", LineKind::BadLine, LineError::UnknownCommand},
    {"S", LineKind::BadLine, LineError::WrongLength},
    {"S10", LineKind::BadLine, LineError::WrongLength},
    {"O1", LineKind::BadLine, LineError::WrongLength},
    {"s03", LineKind::BadLine, LineError::WrongLength},
    {"s03xz", LineKind::BadLine, LineError::NotHexDigit},
    {"Z1", LineKind::BadLine, LineError::UnknownCommand},
    {"M0000000", LineKind::BadLine, LineError::WrongLength},
    {"t01", LineKind::BadLine, LineError::WrongLength},
    {"t010", LineKind::BadLine, LineError::WrongLength},
    {"tG100", LineKind::BadLine, LineError::NotHexDigit},
    {"t8000", LineKind::BadLine, LineError::IdTooLarge},
    {"t0109", LineKind::BadLine, LineError::BadDlc},
    {"t010X", LineKind::BadLine, LineError::BadDlc},
    {"t01020", LineKind::BadLine, LineError::WrongLength},       // DLC 2, no data
    {"t010201", LineKind::BadLine, LineError::WrongLength},      // DLC 2, one byte
    {"t0102010203", LineKind::BadLine, LineError::WrongLength},  // DLC 2, three bytes
    {"t0101G0", LineKind::BadLine, LineError::NotHexDigit},
    {"t0100AB", LineKind::BadLine, LineError::WrongLength},  // DLC 0, data
    {"t7FF8010203040506070809", LineKind::BadLine, LineError::Overlong},
    {"T0000001000", LineKind::BadLine, LineError::ExtendedFrame},
    {"r0100", LineKind::BadLine, LineError::RemoteFrame},
    {"R000000100", LineKind::BadLine, LineError::RemoteFrame},
    {"t01\x01"
     "0",
     LineKind::BadLine, LineError::ControlCharacter},
    {"t01\xC3\xA9", LineKind::BadLine, LineError::ControlCharacter},
};

TEST(Slcan, EveryLineCaseGivesItsKindAndError) {
  for (const LineCase& c : kLineCases) {
    slcan::Parser parser;
    parser.setOpen(true);
    const std::vector<LineKind> kinds = feedAll(parser, std::string(c.line) + "\r");
    ASSERT_EQ(kinds.size(), 1U) << "line '" << c.line << "'";
    EXPECT_EQ(kinds[0], c.kind) << "line '" << c.line << "'";
    EXPECT_EQ(parser.lastError(), c.error) << "line '" << c.line << "'";
    EXPECT_EQ(parser.badLines(), c.kind == LineKind::BadLine ? 1U : 0U)
        << "line '" << c.line << "'";
  }
}

TEST(Slcan, FrameLineFillsTheFrame) {
  slcan::Parser parser;
  parser.setOpen(true);
  ASSERT_EQ(feedAll(parser, "t1038A1b2C3d4E5f60718\r"), std::vector<LineKind>{LineKind::Frame});
  EXPECT_EQ(parser.frame().id, 0x103);
  EXPECT_EQ(parser.frame().dlc, 8);
  const uint8_t expected[8] = {0xA1, 0xB2, 0xC3, 0xD4, 0xE5, 0xF6, 0x07, 0x18};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(parser.frame().data[i], expected[i]) << i;
  }
  ASSERT_EQ(feedAll(parser, "t0102ABCD\r"), std::vector<LineKind>{LineKind::Frame});
  EXPECT_EQ(parser.frame().dlc, 2);
  EXPECT_EQ(parser.frame().data[2], 0) << "bytes beyond the DLC are cleared";
}

TEST(Slcan, FramesNeedAnOpenChannel) {
  slcan::Parser parser;
  EXPECT_EQ(feedAll(parser, "t0100\r"), std::vector<LineKind>{LineKind::BadLine});
  EXPECT_EQ(parser.lastError(), LineError::Closed);
  EXPECT_EQ(feedAll(parser, "S8\rO\rt0100\rC\rt0100\r"),
            (std::vector<LineKind>{LineKind::Setup, LineKind::Open, LineKind::Frame,
                                   LineKind::Close, LineKind::BadLine}));
  EXPECT_EQ(parser.badLines(), 2U);
  EXPECT_EQ(parser.frames(), 1U);
}

TEST(Slcan, BadLineDoesNotSpillIntoTheNext) {
  slcan::Parser parser;
  parser.setOpen(true);
  // An overlong line of garbage, a control byte mid-line, then a good frame: only it is taken.
  const std::string garbage(200, '7');
  EXPECT_EQ(feedAll(parser, garbage + "\r" +
                                "t0\x07"
                                "10\r" +
                                "t0101AA\r"),
            (std::vector<LineKind>{LineKind::BadLine, LineKind::BadLine, LineKind::Frame}));
  EXPECT_EQ(parser.frame().id, 0x010);
  EXPECT_EQ(parser.frame().data[0], 0xAA);
  EXPECT_EQ(parser.badLines(), 2U);
}

TEST(Slcan, CrLfIsOneLineEnd) {
  slcan::Parser parser;
  parser.setOpen(true);
  EXPECT_EQ(feedAll(parser, "O\r\nt0100\r\n"),
            (std::vector<LineKind>{LineKind::Open, LineKind::Frame}));
  EXPECT_EQ(parser.badLines(), 0U);
  // An LF inside a line is a control character.
  EXPECT_EQ(feedAll(parser, "t01\n00\r"), std::vector<LineKind>{LineKind::BadLine});
}

TEST(Slcan, BadLineCounterSaturates) {
  slcan::Parser parser;
  for (uint32_t i = 0; i < 70000; ++i) {
    parser.feed('\r');
  }
  EXPECT_EQ(parser.badLines(), 0xFFFFU);
}

TEST(Slcan, RepliesAreLawicel) {
  char out[8];
  auto text = [&](LineKind kind) { return std::string(out, slcan::reply(kind, out)); };
  EXPECT_EQ(text(LineKind::Open), "\r");
  EXPECT_EQ(text(LineKind::Setup), "\r");
  EXPECT_EQ(text(LineKind::BadLine), "\a");
  EXPECT_EQ(text(LineKind::Frame), "");
  EXPECT_EQ(text(LineKind::Status), "F00\r");
  EXPECT_EQ(text(LineKind::SerialNumber), "NPN01\r");
  EXPECT_EQ(text(LineKind::Version), "V0103\r");
  static_assert(protocol::kProtocolVersion == 3, "update the version reply above");
}

TEST(Slcan, FormatRoundTripsEveryIdAndLength) {
  char line[slcan::kMaxFrameLineBytes];
  for (uint16_t id = 0; id <= 0x7FF; ++id) {
    for (uint8_t dlc = 0; dlc <= 8; ++dlc) {
      protocol::Frame frame = {id, dlc, {0, 0, 0, 0, 0, 0, 0, 0}};
      for (uint8_t i = 0; i < dlc; ++i) {
        frame.data[i] = static_cast<uint8_t>(id * 7 + i * 31);
      }
      const uint8_t n = slcan::formatFrame(frame, line);
      ASSERT_EQ(n, 6 + 2 * dlc);
      ASSERT_EQ(line[n - 1], '\r');
      slcan::Parser parser;
      parser.setOpen(true);
      ASSERT_EQ(feedAll(parser, std::string(line, n)), std::vector<LineKind>{LineKind::Frame});
      ASSERT_EQ(parser.frame().id, id);
      ASSERT_EQ(parser.frame().dlc, dlc);
      for (uint8_t i = 0; i < dlc; ++i) {
        ASSERT_EQ(parser.frame().data[i], frame.data[i]);
      }
    }
  }
  EXPECT_EQ(std::string(line, slcan::formatFrame({0x10, 1, {0xAB}}, line)), "t0101AB\r");
}

TEST(Slcan, FormatRefusesWhatSlcanCannotCarry) {
  char line[slcan::kMaxFrameLineBytes];
  EXPECT_EQ(slcan::formatFrame({0x800, 0, {}}, line), 0);
  EXPECT_EQ(slcan::formatFrame({0x10, 9, {}}, line), 0);
}

}  // namespace
