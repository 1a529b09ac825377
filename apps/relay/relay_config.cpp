// apps/relay/relay_config.cpp — the relay node's configuration image (see relay_config.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/relay_config.hpp"

#include "apps/session/boot_counter.hpp"

namespace relay {
namespace {

constexpr uint8_t kMagic0 = 'R';
constexpr uint8_t kMagic1 = 'N';
constexpr uint8_t kPayloadBytes = kConfigImageBytes - 6;  // after the 4-byte head, before CRC
constexpr uint8_t kFlagInService = 0x01;
// The robot's limits (apps/robot/motion_command_frame.hpp): a relay node never sends a turn the
// robot would refuse.
constexpr uint16_t kMinPipeDiameterMm = 200;
constexpr uint16_t kMaxPipeDiameterMm = 600;
constexpr uint8_t kMinTurnRadiusEighthD = 4;
constexpr uint8_t kTurnPhase = 3;

uint16_t load16(const uint8_t* bytes) {
  return static_cast<uint16_t>(bytes[0] | (static_cast<uint16_t>(bytes[1]) << 8));
}

void store16(uint16_t value, uint8_t* out) {
  out[0] = static_cast<uint8_t>(value);
  out[1] = static_cast<uint8_t>(value >> 8);
}

}  // namespace

ConfigStatus checkConfig(const RelayConfig& config) {
  if (!session::isRelayAddress(config.rna)) {
    return ConfigStatus::BadRna;
  }
  const session::MotionCommandBody& command = config.command;
  if (!session::isCommandInRange(command)) {
    return ConfigStatus::BadCommand;
  }
  if (command.phase == kTurnPhase &&
      (command.pipeDiameterMm < kMinPipeDiameterMm || command.pipeDiameterMm > kMaxPipeDiameterMm ||
       command.turnRadiusEighthD < kMinTurnRadiusEighthD)) {
    return ConfigStatus::BadCommand;
  }
  bool isAllZero = true;
  bool isAllOnes = true;
  for (uint8_t i = 0; i < session::kKeyBytes; ++i) {
    isAllZero = isAllZero && config.key.bytes[i] == 0x00;
    isAllOnes = isAllOnes && config.key.bytes[i] == 0xFF;
  }
  return isAllZero || isAllOnes ? ConfigStatus::KeyNotSet : ConfigStatus::Ok;
}

void encodeConfig(const RelayConfig& config, uint8_t image[kConfigImageBytes]) {
  image[0] = kMagic0;
  image[1] = kMagic1;
  image[2] = kConfigLayoutVersion;
  image[3] = kPayloadBytes;
  store16(config.rna, image + 4);
  const session::MotionCommandBody& command = config.command;
  image[6] = command.phase;
  store16(static_cast<uint16_t>(command.speedMmps), image + 7);
  image[9] = command.turnAngleDeg;
  store16(static_cast<uint16_t>(command.turnAzimuthDeg), image + 10);
  store16(command.pipeDiameterMm, image + 12);
  image[14] = command.turnRadiusEighthD;
  image[15] = config.isInServiceAtBoot ? kFlagInService : 0;
  for (uint8_t i = 0; i < session::kKeyBytes; ++i) {
    image[16 + i] = config.key.bytes[i];
  }
  store16(session::crc16Ccitt(image, kConfigImageBytes - 2), image + kConfigImageBytes - 2);
}

ConfigStatus decodeConfig(const uint8_t image[kConfigImageBytes], RelayConfig& config) {
  bool isBlank = true;
  for (uint8_t i = 0; i < kConfigImageBytes; ++i) {
    isBlank = isBlank && image[i] == 0xFF;
  }
  if (isBlank) {
    return ConfigStatus::Blank;
  }
  if (image[0] != kMagic0 || image[1] != kMagic1) {
    return ConfigStatus::BadMagic;
  }
  if (image[2] != kConfigLayoutVersion || image[3] != kPayloadBytes) {
    return ConfigStatus::BadVersion;
  }
  if (session::crc16Ccitt(image, kConfigImageBytes - 2) != load16(image + kConfigImageBytes - 2)) {
    return ConfigStatus::BadCrc;
  }
  RelayConfig decoded = {};
  decoded.rna = load16(image + 4);
  decoded.command.phase = image[6];
  decoded.command.speedMmps = static_cast<int16_t>(load16(image + 7));
  decoded.command.turnAngleDeg = image[9];
  decoded.command.turnAzimuthDeg = static_cast<int16_t>(load16(image + 10));
  decoded.command.pipeDiameterMm = load16(image + 12);
  decoded.command.turnRadiusEighthD = image[14];
  decoded.isInServiceAtBoot = (image[15] & kFlagInService) != 0;
  for (uint8_t i = 0; i < session::kKeyBytes; ++i) {
    decoded.key.bytes[i] = image[16 + i];
  }
  const ConfigStatus status = checkConfig(decoded);
  if (status == ConfigStatus::Ok) {
    config = decoded;
  }
  return status;
}

kernel::FlashString configStatusName(ConfigStatus status) {
  switch (status) {
    case ConfigStatus::Ok:
      return PN_FLASH_STRING("ok");
    case ConfigStatus::Blank:
      return PN_FLASH_STRING("blank");
    case ConfigStatus::BadMagic:
      return PN_FLASH_STRING("bad_magic");
    case ConfigStatus::BadVersion:
      return PN_FLASH_STRING("bad_version");
    case ConfigStatus::BadCrc:
      return PN_FLASH_STRING("bad_crc");
    case ConfigStatus::BadRna:
      return PN_FLASH_STRING("bad_rna");
    case ConfigStatus::BadCommand:
      return PN_FLASH_STRING("bad_command");
    case ConfigStatus::KeyNotSet:
      return PN_FLASH_STRING("key_not_set");
    case ConfigStatus::StorageError:
      return PN_FLASH_STRING("storage_error");
  }
  return PN_FLASH_STRING("unknown");
}

}  // namespace relay
