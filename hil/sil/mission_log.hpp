// hil/sil/mission_log.hpp — the readable log of a run as it goes: where the robot stopped and
// for which relay node (with the stop error), each fitting entered and how it was left, and the
// lines the firmwares report (the robot's navigator, the relay nodes' uplink).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "hil/sil/mission_report.hpp"
#include "hil/sim/world.hpp"

namespace hil::sil {

class MissionLog {
 public:
  /// Writes to `out` (nullptr: nowhere) about the route's planned stops.
  MissionLog(std::ostream* out, std::vector<PlannedStop> planned);

  /// Every millisecond: logs the stops and fitting passages that are new in `truth`.
  void observe(const sim::GroundTruth& truth);
  /// A line a firmware reported (`source`: "robot", "relay 3").
  void note(double timeS, const std::string& source, const std::string& line);

 private:
  void write(double timeS, const std::string& source, const std::string& text);

  std::ostream* out_;
  std::vector<PlannedStop> planned_;
  std::size_t stopsLogged_ = 0;
  std::size_t turnsEntered_ = 0;
  std::size_t turnsEnded_ = 0;
};

}  // namespace hil::sil
