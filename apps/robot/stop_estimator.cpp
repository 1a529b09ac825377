// apps/robot/stop_estimator.cpp — the stop point estimator (see stop_estimator.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/stop_estimator.hpp"

namespace robot {
namespace {

float absolute(float x) { return x < 0.0f ? -x : x; }

}  // namespace

void StopEstimator::begin(const MissionNode& node, float originM, float odometryScale) {
  node_ = node;
  legM_ = 0.001f * static_cast<float>(node.legMm) * odometryScale;
  predictedM_ = originM + legM_;
  // The profile window is centred on where dead reckoning puts the antenna.
  const float peakM = predictedM_ + 0.001f * static_cast<float>(node.peakOffsetMm);
  binStartM_ = peakM - 0.5f * config_.binM * static_cast<float>(kBins);
  clearProfile();
  peakDone_ = false;
  hasPeakFix_ = false;
  peakM_ = 0.0f;
  rangeSumM_ = 0.0f;
  rangeReadings_ = 0;
  gated_ = 0;
}

void StopEstimator::clearProfile() {
  for (uint8_t i = 0; i < kBins; ++i) {
    binSumDb_[i] = 0;
    binCount_[i] = 0;
  }
  maxDb_ = -1000.0f;
  maxM_ = 0.0f;
  lastHeardM_ = 0.0f;
  rssSamples_ = 0;
}

bool StopEstimator::withinGate(float targetM) const {
  const float gateM = config_.gateM + config_.gateFraction * legM_;
  return absolute(targetM - predictedM_) <= gateM;
}

void StopEstimator::addRss(float odometryM, int16_t rssiDbm) {
  if (peakDone_ || !isPassable(node_.type)) {
    return;  // the profile is frozen once used; a bend's peak lies inside the turn
  }
  if (rssSamples_ != 0 && rssSamples_ < config_.openingSamples &&
      odometryM - lastHeardM_ > config_.peakSilenceM) {
    // A few early packets, then silence: a lucky reception from the edge of the radio range
    // (the PER curve's tail). Opened there, the window would end before the profile does.
    clearProfile();
  }
  if (rssSamples_ == 0 && withinGate(odometryM + config_.windowLeadM -
                                     0.001f * static_cast<float>(node_.peakOffsetMm))) {
    // The first packet: the node is within radio range ahead. Odometry over a long leg may be
    // metres off; the profile is recorded from here on.
    binStartM_ = odometryM - config_.windowLeadM;
  }
  const float position = (odometryM - binStartM_) / config_.binM;
  if (position < 0.0f || position >= static_cast<float>(kBins)) {
    return;
  }
  const uint8_t bin = static_cast<uint8_t>(position);
  if (binCount_[bin] == 0xFFU) {
    return;
  }
  binSumDb_[bin] = static_cast<int16_t>(binSumDb_[bin] + rssiDbm);
  ++binCount_[bin];
  if (rssSamples_ < 0xFFFFU) {
    ++rssSamples_;
  }
  lastHeardM_ = odometryM;
  if (binCount_[bin] >= 2) {
    const float meanDb = static_cast<float>(binSumDb_[bin]) / static_cast<float>(binCount_[bin]);
    if (meanDb > maxDb_) {
      maxDb_ = meanDb;
      maxM_ = binStartM_ + (static_cast<float>(bin) + 0.5f) * config_.binM;
    }
  }
}

void StopEstimator::addRange(float odometryM, float rangeM) {
  if (node_.sightAtStopMm == 0) {
    return;
  }
  const float sightM = 0.001f * static_cast<float>(node_.sightAtStopMm);
  if (rangeM > sightM + config_.rangeUseM || rangeM < sightM - 0.3f) {
    return;
  }
  const float targetM = odometryM + rangeM - sightM;
  if (!withinGate(targetM)) {
    if (gated_ < 0xFFU) {
      ++gated_;
    }
    return;
  }
  if (rangeReadings_ < 0xFFU) {
    rangeSumM_ += targetM;
    ++rangeReadings_;
  }
}

void StopEstimator::update(float odometryM) {
  if (peakDone_ || !isPassable(node_.type)) {
    return;
  }
  const float windowEndM = binStartM_ + config_.binM * static_cast<float>(kBins);
  if (odometryM >= windowEndM) {
    computePeak();
    return;
  }
  if (maxDb_ < -999.0f || rssSamples_ < config_.openingSamples ||
      odometryM - maxM_ < config_.peakMinPastM) {
    return;
  }
  bool fallen = odometryM - lastHeardM_ >= config_.peakSilenceM;
  const float position = (odometryM - binStartM_) / config_.binM;
  if (!fallen && position >= 0.0f) {
    const uint8_t bin = static_cast<uint8_t>(position);
    if (binCount_[bin] >= 2) {
      const float meanDb = static_cast<float>(binSumDb_[bin]) / static_cast<float>(binCount_[bin]);
      fallen = meanDb <= maxDb_ - config_.peakDropDb;
    }
  }
  if (fallen) {
    computePeak();
  }
}

void StopEstimator::computePeak() {
  peakDone_ = true;
  if (maxDb_ < -999.0f) {
    return;
  }
  // Centroid of the profile's excess over (max - window): the RSS falls off symmetrically on
  // both sides of the antenna, so its centre is the point beneath it whatever the absolute
  // level (soil, burial depth, transmit power) is. Bins weigh by their sample count too (a bin
  // of one noisy sample counts little): the robot passes beneath at one speed, and the packet
  // losses fall off alike on both sides.
  const float thresholdDb = maxDb_ - config_.peakWindowDb;
  // A profile cut off on one side (the leg began within the node's range, or the window ended
  // first) has a lopsided centre: no fix then. Its first and last bins must be well below the
  // maximum.
  int16_t first = -1;
  int16_t last = -1;
  for (uint8_t i = 0; i < kBins; ++i) {
    if (binCount_[i] != 0) {
      if (first < 0) {
        first = static_cast<int16_t>(i);
      }
      last = static_cast<int16_t>(i);
    }
  }
  const float edgeDb = maxDb_ - config_.peakEdgeDropDb;
  if (first < 0 ||
      static_cast<float>(binSumDb_[first]) / static_cast<float>(binCount_[first]) > edgeDb ||
      static_cast<float>(binSumDb_[last]) / static_cast<float>(binCount_[last]) > edgeDb) {
    return;
  }
  float weightSum = 0.0f;
  float momentSum = 0.0f;
  uint16_t samples = 0;
  for (uint8_t i = 0; i < kBins; ++i) {
    if (binCount_[i] == 0) {
      continue;
    }
    const float excessDb =
        static_cast<float>(binSumDb_[i]) / static_cast<float>(binCount_[i]) - thresholdDb;
    if (excessDb <= 0.0f) {
      continue;
    }
    const float weight = excessDb * static_cast<float>(binCount_[i]);
    weightSum += weight;
    momentSum += weight * (static_cast<float>(i) + 0.5f);
    samples = static_cast<uint16_t>(samples + binCount_[i]);
  }
  if (samples < config_.peakMinSamples || weightSum <= 0.0f) {
    return;
  }
  const float peakM = binStartM_ + config_.binM * momentSum / weightSum;
  const float targetM = peakM - 0.001f * static_cast<float>(node_.peakOffsetMm);
  if (!withinGate(targetM)) {
    if (gated_ < 0xFFU) {
      ++gated_;
    }
    return;
  }
  peakM_ = peakM;
  hasPeakFix_ = true;
}

StopFix StopEstimator::fix() const {
  if (rangeReadings_ >= config_.rangeMinReadings) {
    return StopFix::Rangefinder;
  }
  if (hasPeakFix_) {
    return StopFix::RssPeak;
  }
  return StopFix::Odometry;
}

float StopEstimator::targetM() const {
  switch (fix()) {
    case StopFix::Rangefinder:
      return rangeSumM_ / static_cast<float>(rangeReadings_);
    case StopFix::RssPeak:
      return peakM_ - 0.001f * static_cast<float>(node_.peakOffsetMm);
    case StopFix::Odometry:
      break;
  }
  return predictedM_;
}

}  // namespace robot
