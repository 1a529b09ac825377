// hil/sil/control_metrics.cpp — control metrics of a SIL run (see control_metrics.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/control_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace hil::sil {

std::optional<MetricWindow> metricWindow(const sim::ControlSpec& spec, double runEndS) {
  if (spec.evaluatedCommand < 0 ||
      static_cast<std::size_t>(spec.evaluatedCommand) >= spec.commands.size()) {
    return std::nullopt;
  }
  const std::size_t index = static_cast<std::size_t>(spec.evaluatedCommand);
  const sim::ScheduledCommand& command = spec.commands[index];
  // A command counts from the millisecond the rig sends it (WorldLink rounds to the tick).
  auto sentS = [](double atS) { return static_cast<double>(std::llround(atS * 1000.0)) / 1000.0; };
  MetricWindow w;
  w.commandAtS = sentS(command.atS);
  // A next command placed by position has no time before the run; the scenario then gives the
  // window's end (the loader insists).
  const bool nextIsTimed =
      index + 1 < spec.commands.size() && !spec.commands[index + 1].atRouteM.has_value();
  w.intervalEndS = nextIsTimed ? sentS(spec.commands[index + 1].atS) : runEndS;
  w.intervalEndS = std::max(w.commandAtS, std::min(w.intervalEndS, runEndS));
  // A window the scenario gives is kept as it is, only cut at the interval's end: a run cut
  // short (--seconds) then has an empty window and null steady-state figures, not figures from
  // a sliver of the transient.
  w.steadyFromS =
      std::max(w.commandAtS, spec.steadyStateFromS.value_or(0.5 * (w.commandAtS + w.intervalEndS)));
  w.steadyToS = std::min(spec.steadyStateToS.value_or(w.intervalEndS), w.intervalEndS);
  w.speedSetpointMps = command.phase == sim::ControlPhase::TrackSpeed ? command.speedMps : 0.0;
  w.speedBandMps =
      std::max(spec.speedBandFraction * std::fabs(w.speedSetpointMps), spec.speedBandMps);
  w.attitudeBandDeg = spec.attitudeBandDeg;
  return w;
}

void ControlMetrics::sample(double timeS, double speedMps, double phiDeg, double psiDeg) {
  if (timeS <= window_.commandAtS || timeS > window_.intervalEndS) {
    return;  // the step response starts after the command and ends with its interval
  }
  ++intervalSamples_;
  const double errorMps = speedMps - window_.speedSetpointMps;
  if (std::fabs(errorMps) <= window_.speedBandMps) {
    if (!speedInBandSinceS_) {
      speedInBandSinceS_ = timeS;
    }
  } else {
    speedInBandSinceS_.reset();
  }
  if (std::fabs(phiDeg) <= window_.attitudeBandDeg &&
      std::fabs(psiDeg) <= window_.attitudeBandDeg) {
    if (!attitudeInBandSinceS_) {
      attitudeInBandSinceS_ = timeS;
    }
  } else {
    attitudeInBandSinceS_.reset();
  }
  if (timeS < window_.steadyFromS || timeS > window_.steadyToS) {
    return;
  }
  if (steadySamples_ == 0) {
    phiMinDeg_ = phiMaxDeg_ = phiDeg;
    psiMinDeg_ = psiMaxDeg_ = psiDeg;
  }
  ++steadySamples_;
  sumSquaredErrorMps2_ += errorMps * errorMps;
  phiMinDeg_ = std::min(phiMinDeg_, phiDeg);
  phiMaxDeg_ = std::max(phiMaxDeg_, phiDeg);
  psiMinDeg_ = std::min(psiMinDeg_, psiDeg);
  psiMaxDeg_ = std::max(psiMaxDeg_, psiDeg);
}

void ControlMetrics::endInterval(double sentS) {
  window_.intervalEndS = std::max(window_.commandAtS, std::min(window_.intervalEndS, sentS));
  window_.steadyToS = std::min(window_.steadyToS, window_.intervalEndS);
  window_.steadyFromS = std::min(window_.steadyFromS, window_.steadyToS);
}

MetricResult ControlMetrics::result() const {
  MetricResult r;
  r.steadySamples = steadySamples_;
  if (intervalSamples_ > 0) {
    if (speedInBandSinceS_) {
      r.speedSettleS = *speedInBandSinceS_ - window_.commandAtS;
    }
    if (attitudeInBandSinceS_) {
      r.attitudeSettleS = *attitudeInBandSinceS_ - window_.commandAtS;
    }
  }
  if (steadySamples_ > 0) {
    r.speedRmsErrorMps = std::sqrt(sumSquaredErrorMps2_ / steadySamples_);
    r.phiBandDeg = 0.5 * (phiMaxDeg_ - phiMinDeg_);
    r.psiBandDeg = 0.5 * (psiMaxDeg_ - psiMinDeg_);
  }
  return r;
}

}  // namespace hil::sil
