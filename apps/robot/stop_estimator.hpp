// apps/robot/stop_estimator.hpp — where the stop point of the relay node ahead is, in the robot's
// odometry: dead reckoning over the mission map's leg length, corrected by the node's RSS peak
// (where the robot can pass beneath the node) or by the forward rangefinder (a bend's outer
// wall, a cap). The paper's robot stopped wherever it first heard the RNA (its limitation
// section); the naive policy is kept only for comparison (docs/navigator.md).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/mission_map.hpp"

namespace robot {

/// What the stop point estimate rests on, from weakest to strongest.
enum class StopFix : uint8_t {
  Odometry = 0,     ///< the leg length from the previous stop point only
  RssPeak = 1,      ///< the centroid of the node's RSS profile, passed beneath
  Rangefinder = 2,  ///< the wall ahead at its mapped distance
};

struct StopEstimatorConfig {
  float binM = 0.06f;  ///< RSS profile bins along the odometry, m (> 0)
  /// The profile window opens this far before the node is first heard (if that is within the
  /// gate of dead reckoning; otherwise it is centred on dead reckoning's antenna), m.
  float windowLeadM = 0.3f;
  /// Fewer packets than this followed by peakSilenceM of silence: an isolated early reception;
  /// the window opens again at the next packet.
  uint8_t openingSamples = 5;
  /// The peak is passed when the binned RSS has dropped this far below its maximum, or the node
  /// has been silent for peakSilenceM, at least peakMinPastM past the maximum.
  float peakDropDb = 6.0f;
  float peakSilenceM = 0.4f;
  float peakMinPastM = 0.5f;
  /// Bins within this of the maximum weigh into the centroid, by their excess over it times
  /// their sample count.
  float peakWindowDb = 4.0f;
  uint8_t peakMinSamples = 20;
  /// The profile's first and last bins must lie this far below its maximum (else it was cut
  /// off on a side: no fix).
  float peakEdgeDropDb = 2.0f;  ///< fewer RSS samples in the window: no peak fix
  /// Rangefinder readings count when at most this much beyond the mapped sight, m.
  float rangeUseM = 1.5f;
  uint8_t rangeMinReadings = 5;
  /// A fix further than this from dead reckoning is refused (a wrong wall, another node), m,
  /// plus gateFraction of the leg length.
  float gateM = 1.0f;
  float gateFraction = 0.05f;
};

/// One leg's estimator: begin() at the previous stop point, then feed every RSS sample of the
/// node ahead and every rangefinder reading with the odometry at that moment. No I/O, O(1) per
/// sample; 64 bins of RSS profile (3.84 m at 6 cm).
class StopEstimator {
 public:
  static constexpr uint8_t kBins = 64;

  explicit StopEstimator(const StopEstimatorConfig& config = StopEstimatorConfig())
      : config_(config) {}

  /// Starts the leg to `node` whose odometry origin (the previous stop point) is `originM`;
  /// `odometryScale` is odometry metres per mapped metre as learnt on the previous legs.
  void begin(const MissionNode& node, float originM, float odometryScale = 1.0f);
  /// An advertisement of the node ahead heard at odometry `odometryM` with `rssiDbm`.
  void addRss(float odometryM, int16_t rssiDbm);
  /// A valid rangefinder reading `rangeM` at odometry `odometryM`.
  void addRange(float odometryM, float rangeM);
  /// Called each period: decides whether the RSS peak is behind (odometry now `odometryM`).
  void update(float odometryM);

  /// The stop point in odometry metres, from the best fix so far.
  float targetM() const;
  /// Dead reckoning alone: origin + leg.
  float predictedM() const { return predictedM_; }
  StopFix fix() const;
  /// The RSS peak was passed and gave a fix (or proved unusable: peakFailed()).
  bool isPeakDone() const { return peakDone_; }
  bool peakFailed() const { return peakDone_ && !hasPeakFix_; }
  /// Where the RSS profile peaks (beneath the antenna), odometry metres (valid with a peak fix).
  float peakM() const { return peakM_; }
  uint16_t rssSamples() const { return rssSamples_; }
  /// Fixes refused by the gate.
  uint8_t gatedFixes() const { return gated_; }

 private:
  bool withinGate(float targetM) const;
  void clearProfile();
  void computePeak();

  StopEstimatorConfig config_;
  MissionNode node_ = {0, ConfigurationType::End, 0, 0, 0, 0, 0};
  float predictedM_ = 0.0f;
  float legM_ = 0.0f;       // the leg in odometry metres
  float binStartM_ = 0.0f;  // odometry of bin 0's start
  int16_t binSumDb_[kBins] = {};
  uint8_t binCount_[kBins] = {};
  float maxDb_ = -1000.0f;
  float maxM_ = 0.0f;
  float lastHeardM_ = 0.0f;
  uint16_t rssSamples_ = 0;
  bool peakDone_ = false;
  bool hasPeakFix_ = false;
  float peakM_ = 0.0f;
  float rangeSumM_ = 0.0f;  // sum of (odometry + range - sight)
  uint8_t rangeReadings_ = 0;
  uint8_t gated_ = 0;
};

}  // namespace robot
