// hil/sim/faults.cpp — names of the world's fault kinds.
// SPDX-License-Identifier: Apache-2.0
#include "hil/sim/faults.hpp"

namespace hil::sim {

namespace {

constexpr FaultKind kKinds[] = {
    FaultKind::ImuStuck,         FaultKind::ImuBias,    FaultKind::EncoderStuck,
    FaultKind::EncoderReversed,  FaultKind::BatterySag, FaultKind::RadioLoss,
    FaultKind::RadioCorruption,  FaultKind::RelayDown,  FaultKind::WrongRna,
    FaultKind::RogueReplay,      FaultKind::RogueForge, FaultKind::FlowSurge,
    FaultKind::MotorStalled,     FaultKind::MotorWeak,  FaultKind::WaterSensorOpen,
    FaultKind::WaterSensorShort, FaultKind::ImuNoisy,   FaultKind::RadioDuplication,
    FaultKind::RadioDelay};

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
    case FaultKind::RelayDown:
      return "relayDown";
    case FaultKind::WrongRna:
      return "wrongRna";
    case FaultKind::RogueReplay:
      return "rogueReplay";
    case FaultKind::RogueForge:
      return "rogueForge";
    case FaultKind::FlowSurge:
      return "flowSurge";
    case FaultKind::MotorStalled:
      return "motorStalled";
    case FaultKind::MotorWeak:
      return "motorWeak";
    case FaultKind::WaterSensorOpen:
      return "waterSensorOpen";
    case FaultKind::WaterSensorShort:
      return "waterSensorShort";
    case FaultKind::ImuNoisy:
      return "imuNoisy";
    case FaultKind::RadioDuplication:
      return "radioDuplication";
    case FaultKind::RadioDelay:
      return "radioDelay";
  }
  return "?";
}

const char* toString(RadioDirection direction) {
  switch (direction) {
    case RadioDirection::ToRobot:
      return "toRobot";
    case RadioDirection::ToRelay:
      return "toRelay";
    case RadioDirection::Both:
      return "both";
  }
  return "?";
}

const char* toString(Forgery forgery) {
  switch (forgery) {
    case Forgery::Mac:
      return "mac";
    case Forgery::Fields:
      return "fields";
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

std::string faultKindNames() {
  std::string names;
  const std::size_t count = sizeof kKinds / sizeof kKinds[0];
  for (std::size_t i = 0; i < count; ++i) {
    names += i == 0 ? "" : i + 1 == count ? " or " : ", ";
    names += toString(kKinds[i]);
  }
  return names;
}

}  // namespace hil::sim
