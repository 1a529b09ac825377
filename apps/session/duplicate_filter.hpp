// apps/session/duplicate_filter.hpp — the receiver's side of exactly-once delivery: drops a data
// packet whose (boot, sequence) it has already delivered, over sequence wrap and robot reboots.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/session/wire.hpp"

namespace session {

enum class DuplicateVerdict : uint8_t {
  New = 0,    ///< deliver it (and acknowledge)
  Duplicate,  ///< delivered before: acknowledge again, do not deliver
  TooOld,     ///< more than kWindow behind the newest: treated as a duplicate
  StaleBoot,  ///< from a boot before the robot's current one: not delivered, not acknowledged
};

/// One robot's packets: the newest boot number, the newest sequence number of that boot and a
/// 32-bit window of the sequences before it (RFC 1982 order, as IPsec's anti-replay window). A
/// newer boot number (the robot restarted) opens a fresh window, so sequence 0 after a reboot is
/// new, not a duplicate.
class DuplicateFilter {
 public:
  static constexpr uint8_t kWindow = 32;

  DuplicateVerdict accept(uint16_t bootId, uint16_t sequence);
  void reset() { isKnown_ = false; }

 private:
  uint32_t window_ = 0;  // bit i: newest_ - i was delivered
  uint16_t bootId_ = 0;
  uint16_t newest_ = 0;
  bool isKnown_ = false;
};

inline DuplicateVerdict DuplicateFilter::accept(uint16_t bootId, uint16_t sequence) {
  if (!isKnown_ || isSerialAfter(bootId, bootId_)) {
    isKnown_ = true;
    bootId_ = bootId;
    newest_ = sequence;
    window_ = 1;
    return DuplicateVerdict::New;
  }
  if (bootId != bootId_) {
    return DuplicateVerdict::StaleBoot;
  }
  if (isSerialAfter(sequence, newest_)) {
    const uint16_t ahead = static_cast<uint16_t>(sequence - newest_);
    window_ = ahead >= kWindow ? 0 : window_ << ahead;
    window_ |= 1;
    newest_ = sequence;
    return DuplicateVerdict::New;
  }
  const uint16_t behind = static_cast<uint16_t>(newest_ - sequence);
  if (behind >= kWindow) {
    return DuplicateVerdict::TooOld;
  }
  const uint32_t bit = static_cast<uint32_t>(1) << behind;
  if ((window_ & bit) != 0) {
    return DuplicateVerdict::Duplicate;
  }
  window_ |= bit;
  return DuplicateVerdict::New;
}

}  // namespace session
