// apps/relay/uplink.hpp — the relay node's uplink to the base station: one event per line on its
// serial port, versioned ("PNU1"), key=value fields a person and a script can read
// (docs/relay.md, "Uplink line format").
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/text_buffer.hpp"
#include "apps/relay/relay_config.hpp"
#include "apps/session/wire.hpp"

namespace relay {

enum class UplinkKind : uint8_t {
  None = 0,      ///< nothing to send
  Boot,          ///< configuration loaded (or not): config=, state=
  Data,          ///< a new measurement, acknowledged
  Duplicate,     ///< a measurement delivered before, acknowledged again, not delivered
  StaleBoot,     ///< a data packet from an earlier robot boot: dropped
  Done,          ///< the robot's Done-Transmission, answered with the command
  Beacon,        ///< the robot's position beacon
  OutOfService,  ///< the node left service (reason=)
  InService,     ///< the node is back in service (console)
  Rejected,      ///< a malformed packet (reason=)
  ConfigSaved,   ///< a new configuration was written
};

enum class ServiceReason : uint8_t { Turned = 0, PassedOn, Console, Config };

struct UplinkEvent {
  UplinkKind kind;
  uint32_t nowMs;                   ///< the relay node's clock
  int8_t rssiDbm;                   ///< of the packet (packet events)
  uint16_t bootId;                  ///< Data, Duplicate, StaleBoot, Done, Beacon
  uint16_t sequence;                ///< Data, Duplicate, StaleBoot, Done, Beacon
  session::Measurement record;      ///< Data
  uint8_t delivered;                ///< Done
  uint8_t undelivered;              ///< Done
  uint32_t counter;                 ///< Done: the command's counter
  session::RobotActivity activity;  ///< Beacon
  uint16_t lastRna;                 ///< Beacon
  uint16_t distanceCm;              ///< Beacon
  session::DecodeError reason;      ///< Rejected
  ServiceReason serviceReason;      ///< OutOfService, InService
  ConfigStatus configStatus;        ///< Boot, ConfigSaved
  uint8_t state;                    ///< Boot: RelayState
};

/// The line format's version: the first word of every line is "PNU" and this number.
constexpr uint8_t kUplinkVersion = 1;
/// A buffer of this many characters holds the longest line (the longest data line is 208).
constexpr uint8_t kUplinkLineCapacity = 224;

/// Formats `event` of node `rna` as one line (no line ending) into `out`: "PNU1 t_ms=.. rna=..
/// ev=<kind> ...". Nothing for UplinkKind::None.
void formatUplinkLine(const UplinkEvent& event, uint16_t rna, common::TextBuffer& out);

}  // namespace relay
