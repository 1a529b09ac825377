// hil/sil/control_metrics.hpp — the SIL report's control metrics: speed tracking and attitude
// settling of one commanded interval, from ground-truth samples (definitions in docs/sil.md).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>

#include "hil/sim/scenario.hpp"

namespace hil::sil {

/// The times and bands one evaluation uses, all in simulated seconds.
struct MetricWindow {
  double commandAtS = 0.0;        ///< the evaluated command's time: settle times count from here
  double intervalEndS = 0.0;      ///< the next command's time, or the end of the run
  double steadyFromS = 0.0;       ///< steady-state window, inclusive at both ends
  double steadyToS = 0.0;         ///<
  double speedSetpointMps = 0.0;  ///< the command's speed (0 for HoldStill)
  double speedBandMps = 0.0;      ///< settled when |speed - set-point| <= this
  double attitudeBandDeg = 0.0;   ///< settled when |phi| and |psi| <= this
};

/// The window of `spec`'s evaluated command for a run that ends at `runEndS`; nullopt when the
/// spec has no evaluated command. The steady-state window defaults to the second half of the
/// command's interval; one given in the scenario ends at the interval's end at the latest (it
/// is empty, steadyFromS > steadyToS, when the run ends before it opens).
std::optional<MetricWindow> metricWindow(const sim::ControlSpec& spec, double runEndS);

/// What one evaluation found; nullopt where there was nothing to measure (no samples in the
/// window) or the response never settled.
struct MetricResult {
  std::optional<double> speedRmsErrorMps;  ///< RMS of speed - set-point over the steady state
  std::optional<double> speedSettleS;      ///< command to entering the speed band for good
  std::optional<double> attitudeSettleS;   ///< command to phi and psi inside their band for good
  std::optional<double> phiBandDeg;        ///< half the peak-to-peak phi in the steady state
  std::optional<double> psiBandDeg;        ///< half the peak-to-peak psi in the steady state
  uint32_t steadySamples = 0;              ///< samples the steady-state figures rest on
};

/// Accumulates samples in time order, keeping no history (a run may be hours long).
class ControlMetrics {
 public:
  explicit ControlMetrics(const MetricWindow& window) : window_(window) {}

  /// One ground-truth sample at `timeS` (after the world's step to that time).
  void sample(double timeS, double speedMps, double phiDeg, double psiDeg);
  /// The next command was sent at `sentS` (a command placed by position: its time is known
  /// only when the robot gets there): the command interval, and the steady-state window with
  /// it, end there. Later samples do not count.
  void endInterval(double sentS);
  MetricResult result() const;
  const MetricWindow& window() const { return window_; }

 private:
  MetricWindow window_;
  // Settling: the time of the first sample of the current unbroken in-band run, if in band now.
  std::optional<double> speedInBandSinceS_;
  std::optional<double> attitudeInBandSinceS_;
  uint32_t intervalSamples_ = 0;
  double sumSquaredErrorMps2_ = 0.0;
  double phiMinDeg_ = 0.0;
  double phiMaxDeg_ = 0.0;
  double psiMinDeg_ = 0.0;
  double psiMaxDeg_ = 0.0;
  uint32_t steadySamples_ = 0;
};

}  // namespace hil::sil
