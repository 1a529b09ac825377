// hil/sil/report.cpp — JSON escaping and the fittings' verdict shared by the SIL runner and the
// HIL rig (report.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "hil/sim/yaml_fields.hpp"

namespace hil::sil {

std::string jsonString(const std::string& text) {
  std::ostringstream out;
  out << '"';
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t length = sim::utf8SequenceLength(text, i);
    if (length == 0) {
      out << "\\ufffd";
      ++i;
      continue;
    }
    if (c == '"' || c == '\\') {
      out << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
          << std::dec;
    } else {
      out.write(text.data() + i, static_cast<std::streamsize>(length));
    }
    i += length;
  }
  out << '"';
  return out.str();
}

std::string jsonNumber(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) {
    return "null";
  }
  std::ostringstream out;
  out << std::setprecision(10) << *value;
  return out.str();
}

std::vector<std::string> fittingFailures(const sim::GroundTruth& truth) {
  std::vector<std::string> failures;
  for (const sim::TurnRecord& turn : truth.turns) {
    if (turn.outcome == sim::TurnOutcome::Succeeded) {
      continue;
    }
    std::ostringstream failure;
    failure << "fitting " << turn.fittingId << " (" << sim::toString(turn.configuration) << "): ";
    if (turn.outcome == sim::TurnOutcome::InProgress) {
      failure << "the robot was still inside when the run ended";
    } else {
      failure << sim::toString(turn.outcome) << ", rotation error " << std::setprecision(3)
              << (turn.rotationAchievedRad - turn.targetRotationRad) * 180.0 / M_PI
              << " deg, largest tilt " << turn.maxTiltRad * 180.0 / M_PI << " deg";
    }
    failures.push_back(failure.str());
  }
  return failures;
}

}  // namespace hil::sil
