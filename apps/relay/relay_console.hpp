// apps/relay/relay_console.hpp — the relay node's console commands: edit the configuration
// (RNA, junction command, key), save it to EEPROM, take the node in or out of service.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/text_buffer.hpp"
#include "apps/relay/relay_config.hpp"

namespace relay {

/// What the application does after a command.
enum class ConsoleAction : uint8_t {
  None = 0,    ///< an error (the reply says which) or nothing to do
  Show,        ///< the reply holds the draft configuration
  Edited,      ///< `draft` was changed (not yet saved)
  Save,        ///< write `draft` (it passed checkConfig) to storage and restart the node on it
  ServiceOn,   ///< RelayNode::setInService(true)
  ServiceOff,  ///< RelayNode::setInService(false)
};

/// Runs one console line (split in place) against `draft`, the configuration being edited:
///   relay                                  show the draft
///   relay rna <1..65534>
///   relay cmd idle | hold | track <mm/s>   the junction's command: -1500..1500 mm/s
///   relay cmd turn <angleDeg 1..180> <azimuthDeg -180..180> <diameterMm 200..600>
///                  <radiusEighthD 4..63>
///   relay key <32 hex digits>              the deployment key (never printed back)
///   relay save                             check and save the draft
///   relay service on | off
/// The reply is "ok ..." or "error: ..." naming what was wrong; on an error `draft` is unchanged.
ConsoleAction runConsoleCommand(char* line, RelayConfig& draft, common::TextBuffer& reply);

/// Parses exactly 32 hex digits (either case) into `key`; false, `key` unchanged, otherwise.
bool parseKey(const char* text, session::Key& key);

}  // namespace relay
