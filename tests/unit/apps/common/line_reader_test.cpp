// tests/unit/apps/common/line_reader_test.cpp — console input: line endings, overlong and garbled
// lines, word splitting, decimal parsing, and the console service's replies.
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/line_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/common/console_service.hpp"
#include "kernel/port/host/virtual_clock.hpp"

namespace {

using Result = common::LineReader::Result;

// The results of feeding `bytes`, with the text of each Line.
std::vector<std::string> feed(common::LineReader& reader, const std::string& bytes) {
  std::vector<std::string> results;
  for (const char c : bytes) {
    switch (reader.push(static_cast<uint8_t>(c))) {
      case Result::Pending:
        break;
      case Result::Line:
        results.emplace_back(std::string("line:") + reader.line());
        break;
      case Result::Overlong:
        results.emplace_back("overlong");
        break;
      case Result::BadCharacter:
        results.emplace_back("bad");
        break;
    }
  }
  return results;
}

TEST(LineReaderTest, EndsLinesAtCrLfOrCrLfAndSkipsEmptyOnes) {
  common::LineReader reader;
  EXPECT_EQ(feed(reader, "motion idle\r\nmotion hold\nmotion\r\r\n\n"),
            (std::vector<std::string>{"line:motion idle", "line:motion hold", "line:motion"}));
  EXPECT_TRUE(feed(reader, "partial").empty()) << "no line before its ending";
  EXPECT_EQ(feed(reader, "\n"), std::vector<std::string>{"line:partial"});
}

TEST(LineReaderTest, TakesExactlyTheCapacityAndRejectsOneMoreWhole) {
  common::LineReader reader;
  const std::string longest(common::LineReader::kCapacity, 'x');
  EXPECT_EQ(feed(reader, longest + "\n"), std::vector<std::string>{"line:" + longest});
  EXPECT_EQ(feed(reader, longest + "yz\n"), std::vector<std::string>{"overlong"});
  EXPECT_EQ(feed(reader, "ok\n"), std::vector<std::string>{"line:ok"})
      << "the next line starts afresh, without the overlong one's tail";
}

TEST(LineReaderTest, RejectsLinesWithControlOrNonAsciiBytes) {
  common::LineReader reader;
  EXPECT_EQ(feed(reader, std::string("mot\x01ion\n") + "a\xC3\xA9\n" + "\x1b[A\n" + "x\n"),
            (std::vector<std::string>{"bad", "bad", "bad", "line:x"}));
}

TEST(LineReaderTest, SplitsWordsAtRunsOfSpaces) {
  char line[] = "  motion   track 0.2 ";
  const char* words[3] = {};
  ASSERT_EQ(common::splitWords(line, words, 3), 3U);
  EXPECT_STREQ(words[0], "motion");
  EXPECT_STREQ(words[1], "track");
  EXPECT_STREQ(words[2], "0.2");
  char many[] = "a b c d";
  EXPECT_EQ(common::splitWords(many, words, 3), 4U) << "more words than room is said";
  char none[] = "   ";
  EXPECT_EQ(common::splitWords(none, words, 3), 0U);
}

TEST(LineReaderTest, ParsesPlainDecimalsAndRejectsTheRest) {
  struct Case {
    const char* text;
    bool isValid;
    float value;
  };
  const Case cases[] = {{"0.2", true, 0.2f},
                        {"-1.5", true, -1.5f},
                        {"+90", true, 90.0f},
                        {"135", true, 135.0f},
                        {".5", true, 0.5f},
                        {"7.", true, 7.0f},
                        {"0.0000001", false, 0},
                        {"", false, 0},
                        {"-", false, 0},
                        {".", false, 0},
                        {"1.2.3", false, 0},
                        {"1e3", false, 0},
                        {"0x10", false, 0},
                        {"12345678", false, 0},
                        {" 1", false, 0},
                        {"--1", false, 0},
                        {"1234567", true, 1234567.0f}};
  for (const Case& c : cases) {
    float value = -99.0f;
    EXPECT_EQ(common::parseDecimal(c.text, value), c.isValid) << c.text;
    EXPECT_EQ(value, c.isValid ? c.value : -99.0f) << c.text;
  }
}

// ---- The console service's input side ----------------------------------------------------------

std::string input;
std::size_t inputRead = 0;
std::string output;
std::vector<std::string> handled;

bool fakeSource(uint8_t& byte) {
  if (inputRead == input.size()) {
    return false;
  }
  byte = static_cast<uint8_t>(input[inputRead++]);
  return true;
}
uint8_t fakeSink(const char* data, uint8_t length) {
  output.append(data, length);
  return length;
}
void recordingHandler(void*, char* line, common::TextBuffer& reply) {
  handled.emplace_back(line);
  reply.append("ok ").append(line);
}
void noTask(void*) {}

class ConsoleInputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    kernel::port::host::reset();
    input.clear();
    inputRead = 0;
    output.clear();
    handled.clear();
  }
  const kernel::TaskSpec tasks_[1] = {{"t", &noTask, 1, 0, 100}};
  kernel::Scheduler<1> scheduler_{tasks_};
};

TEST_F(ConsoleInputTest, RepliesToEachLineAndRejectsBadOnesWithAnError) {
  common::ConsoleService service(&fakeSink, scheduler_, {0, nullptr}, &fakeSource,
                                 &recordingHandler);
  input = "motion track 0.2\r\n" + std::string(60, 'z') + "\nmo\x7fve\nmotion idle\n";
  for (int i = 0; i < 10; ++i) {
    service.run();
  }
  EXPECT_EQ(handled, (std::vector<std::string>{"motion track 0.2", "motion idle"}));
  EXPECT_EQ(output,
            "ok motion track 0.2\r\n"
            "error: line longer than 48 characters, ignored\r\n"
            "error: line with a control or non-ASCII byte, ignored\r\n"
            "ok motion idle\r\n");
}

TEST_F(ConsoleInputTest, WithoutAHandlerEveryLineGetsAnError) {
  common::ConsoleService service(&fakeSink, scheduler_, {0, nullptr}, &fakeSource, nullptr);
  input = "motion hold\n";
  service.run();
  EXPECT_EQ(output, "error: this image takes no commands\r\n");
}

uint16_t lostBytes = 0;
uint16_t fakeLossCounter() { return lostBytes; }

// "motion track 0.2\nmotion id" waited in the ring when "le\nmo" was lost; "tion hold\n" came
// after. Neither the waiting bytes nor the spliced "motion idtion hold" may run.
TEST_F(ConsoleInputTest, LostInputDropsWhatWaitsAndTheSplicedLine) {
  common::ConsoleService service(&fakeSink, scheduler_, {0, nullptr}, &fakeSource,
                                 &recordingHandler, &fakeLossCounter);
  lostBytes = 3;
  service.run();  // the counter starts at 0 in the service: a loss before its first run counts
  input = "motion track 0.2\nmotion id";
  lostBytes = 8;
  service.run();
  input += "tion hold\nmotion idle\n";
  for (int i = 0; i < 5; ++i) {
    service.run();
  }
  EXPECT_EQ(handled, std::vector<std::string>{"motion idle"});
  EXPECT_EQ(output,
            "error: console input lost (receive overflow), dropped up to the next line end\r\n"
            "error: console input lost (receive overflow), dropped up to the next line end\r\n"
            "ok motion idle\r\n");
}

uint8_t stuckSink(const char*, uint8_t) { return 0; }

TEST_F(ConsoleInputTest, TheNextLineIsHeldWhileAReplyIsBeingSent) {
  common::ConsoleService service(&stuckSink, scheduler_, {0, nullptr}, &fakeSource,
                                 &recordingHandler);
  input = "a\nb\n";
  service.run();  // "a" read and its reply queued; the sink takes nothing
  service.run();
  service.run();
  EXPECT_EQ(handled, std::vector<std::string>{"a"}) << "b's reply waits for a's to go out";
  EXPECT_EQ(inputRead, 4U) << "\"b\\n\" was read and is held";
}

TEST_F(ConsoleInputTest, ALineEndingWhileOutputIsBusyIsHeldForItsReply) {
  common::ConsoleService service(&stuckSink, scheduler_, {0, nullptr}, &fakeSource,
                                 &recordingHandler);
  service.console().line().append("a status line");
  service.console().send();  // the sink takes nothing: busy
  input = "motion idle\nmotion hold\n";
  service.run();
  EXPECT_TRUE(handled.empty()) << "no reply can go out yet";
  EXPECT_EQ(inputRead, 12U) << "the first line was read and is held; the second waits";
}

}  // namespace

// The app's own lines (the relay's uplink): each one whole, after a pending reply, before more
// of a status report, none lost while the console is busy.
int appLinesLeft = 0;
bool appLines(void*, common::TextBuffer& line) {
  if (appLinesLeft == 0) {
    return false;
  }
  line.append("PNU1 line ").appendUnsigned(static_cast<uint16_t>(appLinesLeft--));
  return true;
}

TEST_F(ConsoleInputTest, AppLinesGoOutAfterAReplyAndEachWhole) {
  common::ConsoleService service(&fakeSink, scheduler_, {0, nullptr}, &fakeSource,
                                 &recordingHandler);
  service.setAppOutput(&appLines);
  appLinesLeft = 2;
  input = "relay\n";
  for (int i = 0; i < 6; ++i) {
    service.run();
  }
  EXPECT_EQ(output, "ok relay\r\nPNU1 line 2\r\nPNU1 line 1\r\n");
}
