// hil/sil/mission_log.cpp — the run's readable log (mission_log.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/mission_log.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace hil::sil {

MissionLog::MissionLog(std::ostream* out, std::vector<PlannedStop> planned)
    : out_(out), planned_(std::move(planned)) {}

void MissionLog::write(double timeS, const std::string& source, const std::string& text) {
  if (out_ == nullptr) {
    return;
  }
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "[%9.3f s] ", timeS);
  *out_ << stamp << source << ": " << text << '\n';
}

void MissionLog::note(double timeS, const std::string& source, const std::string& line) {
  write(timeS, source, line);
}

void MissionLog::observe(const sim::GroundTruth& truth) {
  char text[256];
  for (; stopsLogged_ < truth.stops.size(); ++stopsLogged_) {
    const sim::StopEvent& stop = truth.stops[stopsLogged_];
    const double at = stop.position.routeDistanceM;
    // The planned stop nearest this one, to say which node it was for and how far off.
    const PlannedStop* nearest = nullptr;
    for (const PlannedStop& p : planned_) {
      if (nearest == nullptr ||
          std::abs(p.intendedRouteM - at) < std::abs(nearest->intendedRouteM - at)) {
        nearest = &p;
      }
    }
    if (nearest != nullptr) {
      std::snprintf(text, sizeof text,
                    "stopped at %.3f m in %s; nearest planned stop: rna %u at %s (%s), %.3f m, "
                    "error %+.1f cm",
                    at, stop.position.id.c_str(), static_cast<unsigned>(nearest->rna),
                    nearest->fittingId.c_str(), sim::toString(nearest->configuration),
                    nearest->intendedRouteM, (at - nearest->intendedRouteM) * 100.0);
    } else {
      std::snprintf(text, sizeof text, "stopped at %.3f m in %s", at, stop.position.id.c_str());
    }
    write(stop.timeS, "world", text);
  }
  for (; turnsEntered_ < truth.turns.size(); ++turnsEntered_) {
    const sim::TurnRecord& turn = truth.turns[turnsEntered_];
    std::snprintf(text, sizeof text, "enters %s (%s)", turn.fittingId.c_str(),
                  sim::toString(turn.configuration));
    write(turn.entryTimeS, "world", text);
  }
  while (turnsEnded_ < truth.turns.size() &&
         truth.turns[turnsEnded_].outcome != sim::TurnOutcome::InProgress) {
    const sim::TurnRecord& turn = truth.turns[turnsEnded_];
    std::snprintf(text, sizeof text,
                  "leaves %s: %s, rotation %.1f of %.1f deg, largest tilt %.1f deg",
                  turn.fittingId.c_str(), sim::toString(turn.outcome),
                  turn.rotationAchievedRad * 180.0 / M_PI, turn.targetRotationRad * 180.0 / M_PI,
                  turn.maxTiltRad * 180.0 / M_PI);
    write(turn.endTimeS, "world", text);
    ++turnsEnded_;
  }
}

}  // namespace hil::sil
