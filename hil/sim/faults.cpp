// hil/sim/faults.cpp — names of the world's fault kinds.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/faults.hpp"

namespace hil::sim {

namespace {

constexpr FaultKind kKinds[] = {FaultKind::ImuStuck,       FaultKind::ImuBias,
                                FaultKind::EncoderStuck,   FaultKind::EncoderReversed,
                                FaultKind::BatterySag,     FaultKind::RadioLoss,
                                FaultKind::RadioCorruption};

}  // namespace

const char* toString(FaultKind kind) {
  switch (kind) {
    case FaultKind::ImuStuck:
      return "imuStuck";
    case FaultKind::ImuBias:
      return "imuBias";
    case FaultKind::EncoderStuck:
      return "encoderStuck";
    case FaultKind::EncoderReversed:
      return "encoderReversed";
    case FaultKind::BatterySag:
      return "batterySag";
    case FaultKind::RadioLoss:
      return "radioLoss";
    case FaultKind::RadioCorruption:
      return "radioCorruption";
  }
  return "?";
}

std::optional<FaultKind> faultKindNamed(const std::string& name) {
  for (const FaultKind kind : kKinds) {
    if (name == toString(kind)) {
      return kind;
    }
  }
  return std::nullopt;
}

}  // namespace hil::sim
