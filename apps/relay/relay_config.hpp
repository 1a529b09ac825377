// apps/relay/relay_config.hpp — a relay node's configuration (RNA, its junction's motion command,
// the deployment key) and its EEPROM image with a layout version and CRC, so that a blank or
// corrupt EEPROM is recognised and never advertised (docs/relay.md, "EEPROM layout").
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/session/speck_cmac.hpp"
#include "apps/session/wire.hpp"
#include "kernel/progmem.hpp"

namespace relay {

struct RelayConfig {
  uint16_t rna;                        ///< this node's address, 1..65534
  session::MotionCommandBody command;  ///< what the robot is told at this junction
  session::Key key;                    ///< the deployment's MAC key
  bool isInServiceAtBoot;              ///< false: the node starts out of service
};

enum class ConfigStatus : uint8_t {
  Ok = 0,
  Blank,         ///< every byte 0xFF (never written)
  BadMagic,      ///< not a relay configuration
  BadVersion,    ///< a layout this firmware does not know
  BadCrc,        ///< damaged
  BadRna,        ///< RNA 0 or 0xFFFF
  BadCommand,    ///< a field out of range, or a turn without its geometry
  KeyNotSet,     ///< all-zero or all-0xFF key
  StorageError,  ///< the storage refused the read
};

/// Image bytes: 'R' 'N', layout version, payload length, RNA, command (9), flags, key (16),
/// CRC-16/CCITT-FALSE (session::crc16Ccitt) over all bytes before it (little-endian).
constexpr uint8_t kConfigLayoutVersion = 1;
constexpr uint8_t kConfigImageBytes = 34;
/// Where the image lives: the relay image uses no other EEPROM.
constexpr uint16_t kConfigAddress = 0x0000;

/// Why a configuration may not be used (Ok when it may); checks ranges, not the CRC.
ConfigStatus checkConfig(const RelayConfig& config);
/// Writes the image of `config` into `image`.
void encodeConfig(const RelayConfig& config, uint8_t image[kConfigImageBytes]);
/// Reads an image; `config` is set only when the result is Ok.
ConfigStatus decodeConfig(const uint8_t image[kConfigImageBytes], RelayConfig& config);
/// Short name for the console and the uplink ("ok", "blank", "bad_crc", ...).
kernel::FlashString configStatusName(ConfigStatus status);

/// The configuration in a byte store. `Storage` provides
///   bool read(uint16_t address, uint8_t* out, uint16_t length);
///   bool update(uint16_t address, const uint8_t* data, uint16_t length);
/// where update() may finish later (avr::Eeprom): the image is kept here until then.
template <typename Storage>
class ConfigStore {
 public:
  explicit ConfigStore(Storage& storage, uint16_t address = kConfigAddress)
      : storage_(storage), address_(address) {}

  ConfigStatus load(RelayConfig& config) {
    if (!storage_.read(address_, image_, kConfigImageBytes)) {
      return ConfigStatus::StorageError;
    }
    return decodeConfig(image_, config);
  }

  /// Starts writing `config`; false (nothing written) when it is not valid or the storage is
  /// busy.
  bool save(const RelayConfig& config) {
    if (checkConfig(config) != ConfigStatus::Ok) {
      return false;
    }
    encodeConfig(config, image_);
    return storage_.update(address_, image_, kConfigImageBytes);
  }

 private:
  Storage& storage_;
  uint16_t address_;
  uint8_t image_[kConfigImageBytes] = {};
};

}  // namespace relay
