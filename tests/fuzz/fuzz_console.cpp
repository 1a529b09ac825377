// tests/fuzz/fuzz_console.cpp — libFuzzer target: the console's line reader (apps/common) and the
// robot's command parser (apps/robot/motion_console) on arbitrary received bytes, with
// occasional receive gaps. Every line the reader completes is run as a command.
// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <cstring>

#include "apps/common/line_reader.hpp"
#include "apps/common/text_buffer.hpp"
#include "apps/robot/motion_console.hpp"
#include "tests/fuzz/fuzz_input.hpp"

namespace {

// What runConsoleCommand may leave in force (apps/robot/motion_console.hpp).
void checkCommand(const robot::MotionCommand& c, const robot::TurnGeometry& g) {
  FUZZ_CHECK(std::isfinite(c.speedMps) && std::fabs(c.speedMps) <= 1.5f);
  FUZZ_CHECK(std::isfinite(c.turnAngleRad) && c.turnAngleRad >= 0.0f && c.turnAngleRad <= 3.1416f);
  FUZZ_CHECK(std::isfinite(c.turnAzimuthRad) && std::fabs(c.turnAzimuthRad) <= 3.1416f);
  FUZZ_CHECK(std::isfinite(g.pipeDiameterM) && g.pipeDiameterM >= 0.2f && g.pipeDiameterM <= 0.6f);
  FUZZ_CHECK(std::isfinite(g.turnRadiusDiameters) && g.turnRadiusDiameters >= 0.5f &&
             g.turnRadiusDiameters <= 63.0f / 8.0f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Input in(data, size);
  common::LineReader reader;
  robot::MotionCommand command = {robot::MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  robot::TurnGeometry geometry = robot::kBootTurnGeometry;
  char replyStorage[96];
  common::TextBuffer reply(replyStorage, sizeof replyStorage);
  while (!in.empty()) {
    const uint8_t byte = in.byte();
    if (byte == 0x1F && !in.empty() && (in.byte() & 0x0FU) == 0) {
      reader.discardUntilLineEnd();  // a receive gap (ring overrun) before the next byte
      continue;
    }
    const common::LineReader::Result result = reader.push(byte);
    if (result != common::LineReader::Result::Line) {
      continue;
    }
    char* line = reader.line();
    const std::size_t length = std::strlen(line);
    FUZZ_CHECK(length > 0 && length <= common::LineReader::kCapacity);
    for (std::size_t i = 0; i < length; ++i) {
      FUZZ_CHECK(line[i] >= 0x20 && line[i] < 0x7F);
    }
    reply.clear();
    robot::runConsoleCommand(line, command, geometry, reply);
    FUZZ_CHECK(reply.length() > 0 && reply.length() < sizeof replyStorage);
    FUZZ_CHECK(std::strlen(reply.text()) == reply.length());
    checkCommand(command, geometry);
  }
  return 0;
}
