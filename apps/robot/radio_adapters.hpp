// apps/robot/radio_adapters.hpp — between the robot's mission logic and the radio session: the
// sampler's records of one stop as the measurement a data packet carries, and a relay node's
// authenticated motion command as the way through its fitting the navigator checks.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/mission_map.hpp"
#include "apps/robot/navigator.hpp"
#include "apps/robot/sampler.hpp"
#include "apps/session/wire.hpp"

namespace robot {

/// The five records of one stop as one measurement: each value in milli-units of its sensor
/// (rounded, clamped to the int32 range), flag bit i set when sensor i's status is not Ok.
session::Measurement measurementFrom(const MeasurementRecord* records, uint8_t count,
                                     uint32_t takenMs);

/// What a relay node's command says about the way through its fitting, which the map knows as
/// `mapped`: a turn (phase 3) by the fitting's own angle is the turning way (a bend, a branch);
/// go on (phase 1) is a tee's or wye's run; hold (phase 2) the route's end. False for anything
/// else (a turn by another angle, go on at a bend, ...): the navigator counts it as refused.
bool relayCommandFrom(const session::MotionCommandBody& body, uint16_t rna,
                      ConfigurationType mapped, RelayCommand& command);

}  // namespace robot
