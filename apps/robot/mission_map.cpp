// apps/robot/mission_map.cpp — the mission map: checks, default, EEPROM image, console form.
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/mission_map.hpp"

#include "apps/common/line_reader.hpp"
#include "kernel/progmem.hpp"

namespace robot {
namespace {

constexpr uint16_t kMinLegMm = 100;
constexpr uint32_t kMaxLegMm = 2000000;
constexpr int16_t kMaxOffsetMm = 2000;
constexpr uint16_t kMinSightMm = 50;
constexpr uint16_t kMaxSightMm = 2000;
constexpr uint16_t kMinDiameterMm = 200;
constexpr uint16_t kMaxDiameterMm = 600;
constexpr uint8_t kMinRadiusEighthD = 4;
constexpr uint8_t kMaxRadiusEighthD = 63;
constexpr uint8_t kMaxWords = 10;

// The compiled-in map: generated from hil/scenarios/mission-network.yaml by
// tests/unit/apps/robot/mission_scenario_test.cpp's printout (the test fails when they differ).
const MissionNode kDefaultNodes[] PN_PROGMEM = {
    {1, ConfigurationType::Bend45, 5500, 209, 410, 356, 12},
    {2, ConfigurationType::TeeRun, 5597, 0, 0, 356, 0},
    {3, ConfigurationType::Bend90, 5178, 419, 410, 356, 12},
    {4, ConfigurationType::WyeBranch, 6838, 178, 0, 356, 8},
    {5, ConfigurationType::Bend135, 5279, 628, 410, 356, 12},
    {6, ConfigurationType::TeeBranch, 7257, 178, 0, 356, 6},
    {7, ConfigurationType::End, 4019, 400, 340, 356, 0},
};
constexpr uint8_t kDefaultCount = sizeof kDefaultNodes / sizeof kDefaultNodes[0];
static_assert(kDefaultCount <= kMaxMissionNodes, "default map too long");

// Names padded to one width so that the table is one flash array.
constexpr uint8_t kTypeNameBytes = 10;
const char kTypeNames[kConfigurationTypeCount][kTypeNameBytes] PN_PROGMEM = {
    "bend45", "bend90", "bend135", "teeRun", "teeBranch", "wyeRun", "wyeBranch", "end"};

bool isSameFlashText(const char* text, const char* flash) {
  for (uint8_t i = 0; i < kTypeNameBytes; ++i) {
    const char c = kernel::progmemRead(flash + i);
    if (c != text[i]) {
      return false;
    }
    if (c == '\0') {
      return true;
    }
  }
  return false;
}

bool parseUnsigned(const char* word, uint32_t max, uint32_t& value) {
  if (word[0] == '\0') {
    return false;
  }
  uint32_t v = 0;
  for (const char* c = word; *c != '\0'; ++c) {
    if (*c < '0' || *c > '9' || c - word >= 7) {
      return false;
    }
    v = v * 10U + static_cast<uint32_t>(*c - '0');
  }
  if (v > max) {
    return false;
  }
  value = v;
  return true;
}

bool parseSigned(const char* word, int32_t& value) {
  const bool negative = word[0] == '-';
  uint32_t magnitude = 0;
  if (!parseUnsigned(negative ? word + 1 : word, 999999U, magnitude)) {
    return false;
  }
  value = negative ? -static_cast<int32_t>(magnitude) : static_cast<int32_t>(magnitude);
  return true;
}

void putU32(uint8_t* out, uint32_t value) {
  for (uint8_t i = 0; i < 4; ++i) {
    out[i] = static_cast<uint8_t>(value >> (24 - 8 * i));
  }
}

uint32_t getU32(const uint8_t* in) {
  uint32_t value = 0;
  for (uint8_t i = 0; i < 4; ++i) {
    value = (value << 8) | in[i];
  }
  return value;
}

void putU16(uint8_t* out, uint16_t value) {
  out[0] = static_cast<uint8_t>(value >> 8);
  out[1] = static_cast<uint8_t>(value & 0xFFU);
}

uint16_t getU16(const uint8_t* in) {
  return static_cast<uint16_t>((static_cast<uint16_t>(in[0]) << 8) | in[1]);
}

void appendError(common::TextBuffer& reply, kernel::FlashString what) {
  reply.append(PN_FLASH_STRING("error: ")).append(what);
}

}  // namespace

kernel::FlashString configurationName(ConfigurationType type) {
  uint8_t index = static_cast<uint8_t>(type);
  if (index >= kConfigurationTypeCount) {
    index = static_cast<uint8_t>(ConfigurationType::End);  // unreachable: types are checked
  }
  return kernel::FlashString{kTypeNames[index]};
}

bool parseConfigurationType(const char* name, ConfigurationType& type) {
  for (uint8_t i = 0; i < kConfigurationTypeCount; ++i) {
    if (isSameFlashText(name, kTypeNames[i])) {
      type = static_cast<ConfigurationType>(i);
      return true;
    }
  }
  return false;
}

uint8_t configurationTurnDeg(ConfigurationType type) {
  switch (type) {
    case ConfigurationType::Bend45:
    case ConfigurationType::WyeBranch:
      return 45;
    case ConfigurationType::Bend90:
    case ConfigurationType::TeeBranch:
      return 90;
    case ConfigurationType::Bend135:
      return 135;
    case ConfigurationType::TeeRun:
    case ConfigurationType::WyeRun:
    case ConfigurationType::End:
      break;
  }
  return 0;
}

bool isPassable(ConfigurationType type) {
  return type == ConfigurationType::TeeRun || type == ConfigurationType::TeeBranch ||
         type == ConfigurationType::WyeRun || type == ConfigurationType::WyeBranch;
}

bool isStraightThrough(ConfigurationType type) {
  return type == ConfigurationType::TeeRun || type == ConfigurationType::WyeRun;
}

int8_t MissionMap::indexOf(uint16_t rna) const {
  for (uint8_t i = 0; i < count && i < kMaxMissionNodes; ++i) {
    if (nodes[i].rna == rna) {
      return static_cast<int8_t>(i);
    }
  }
  return -1;
}

MapError checkNode(const MissionNode& node) {
  if (node.rna == 0) {
    return MapError::ZeroRna;
  }
  if (node.legMm < kMinLegMm || node.legMm > kMaxLegMm) {
    return MapError::LegOutOfRange;
  }
  if (node.peakOffsetMm < -kMaxOffsetMm || node.peakOffsetMm > kMaxOffsetMm) {
    return MapError::OffsetOutOfRange;
  }
  if (node.sightAtStopMm != 0 &&
      (node.sightAtStopMm < kMinSightMm || node.sightAtStopMm > kMaxSightMm)) {
    return MapError::SightOutOfRange;
  }
  if (node.pipeDiameterMm < kMinDiameterMm || node.pipeDiameterMm > kMaxDiameterMm) {
    return MapError::DiameterOutOfRange;
  }
  if (static_cast<uint8_t>(node.type) >= kConfigurationTypeCount) {
    return MapError::RadiusOutOfRange;  // unreachable through the parsers: a corrupt type
  }
  const bool turns = configurationTurnDeg(node.type) != 0;
  const bool hasRadius =
      node.turnRadiusEighthD >= kMinRadiusEighthD && node.turnRadiusEighthD <= kMaxRadiusEighthD;
  if (turns ? !hasRadius : node.turnRadiusEighthD != 0) {
    return MapError::RadiusOutOfRange;
  }
  return MapError::None;
}

MapError checkMap(const MissionMap& map) {
  if (map.count == 0) {
    return MapError::Empty;
  }
  if (map.count > kMaxMissionNodes) {
    return MapError::TooManyNodes;
  }
  for (uint8_t i = 0; i < map.count; ++i) {
    const MapError error = checkNode(map.nodes[i]);
    if (error != MapError::None) {
      return error;
    }
    for (uint8_t j = 0; j < i; ++j) {
      if (map.nodes[j].rna == map.nodes[i].rna) {
        return MapError::DuplicateRna;
      }
    }
    if (map.nodes[i].type == ConfigurationType::End && i + 1 != map.count) {
      return MapError::EndNotLast;
    }
  }
  return MapError::None;
}

kernel::FlashString mapErrorName(MapError error) {
  switch (error) {
    case MapError::None:
      return PN_FLASH_STRING("none");
    case MapError::Empty:
      return PN_FLASH_STRING("empty");
    case MapError::TooManyNodes:
      return PN_FLASH_STRING("too many nodes");
    case MapError::ZeroRna:
      return PN_FLASH_STRING("rna 0");
    case MapError::DuplicateRna:
      return PN_FLASH_STRING("duplicate rna");
    case MapError::LegOutOfRange:
      return PN_FLASH_STRING("legMm outside 100..2000000");
    case MapError::OffsetOutOfRange:
      return PN_FLASH_STRING("peakOffsetMm outside -2000..2000");
    case MapError::SightOutOfRange:
      return PN_FLASH_STRING("sightMm neither 0 nor 50..2000");
    case MapError::DiameterOutOfRange:
      return PN_FLASH_STRING("diameterMm outside 200..600");
    case MapError::RadiusOutOfRange:
      return PN_FLASH_STRING("radius: a turn needs 4..63 eighths of D, a run 0");
    case MapError::EndNotLast:
      return PN_FLASH_STRING("end before the last node");
  }
  return PN_FLASH_STRING("?");
}

void defaultMissionMap(MissionMap& map) {
  map.count = kDefaultCount;
  for (uint8_t i = 0; i < kDefaultCount; ++i) {
    kernel::progmemCopy(&map.nodes[i], &kDefaultNodes[i], sizeof(MissionNode));
  }
}

uint16_t crc16Ccitt(const uint8_t* data, uint16_t length) {
  uint16_t crc = 0xFFFFU;
  for (uint16_t i = 0; i < length; ++i) {
    crc = static_cast<uint16_t>(crc ^ (static_cast<uint16_t>(data[i]) << 8));
    for (uint8_t bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000U) != 0 ? static_cast<uint16_t>((crc << 1) ^ 0x1021U)
                                 : static_cast<uint16_t>(crc << 1);
    }
  }
  return crc;
}

uint16_t serialiseMap(const MissionMap& map, uint8_t* out) {
  const uint8_t count = map.count > kMaxMissionNodes ? kMaxMissionNodes : map.count;
  out[0] = 'P';
  out[1] = 'M';
  out[2] = kMapImageVersion;
  out[3] = count;
  uint8_t* p = out + 4;
  for (uint8_t i = 0; i < count; ++i) {
    const MissionNode& n = map.nodes[i];
    putU16(p, n.rna);
    p[2] = static_cast<uint8_t>(n.type);
    putU32(p + 3, n.legMm);
    putU16(p + 7, static_cast<uint16_t>(n.peakOffsetMm));
    putU16(p + 9, n.sightAtStopMm);
    putU16(p + 11, n.pipeDiameterMm);
    p[13] = n.turnRadiusEighthD;
    p += kNodeImageBytes;
  }
  const uint16_t length = static_cast<uint16_t>(p - out);
  putU16(p, crc16Ccitt(out, length));
  return static_cast<uint16_t>(length + 2);
}

ImageError deserialiseMap(const uint8_t* image, uint16_t length, MissionMap& map) {
  if (length < 4 || image[0] != 'P' || image[1] != 'M') {
    return ImageError::BadMagic;
  }
  if (image[2] != kMapImageVersion) {
    return ImageError::BadVersion;
  }
  const uint8_t count = image[3];
  if (count == 0 || count > kMaxMissionNodes ||
      length != static_cast<uint16_t>(4 + count * kNodeImageBytes + 2)) {
    return ImageError::BadLength;
  }
  const uint16_t body = static_cast<uint16_t>(length - 2);
  if (getU16(image + body) != crc16Ccitt(image, body)) {
    return ImageError::BadCrc;
  }
  MissionMap read;
  read.count = count;
  const uint8_t* p = image + 4;
  for (uint8_t i = 0; i < count; ++i) {
    MissionNode& n = read.nodes[i];
    n.rna = getU16(p);
    if (p[2] >= kConfigurationTypeCount) {
      return ImageError::BadContent;
    }
    n.type = static_cast<ConfigurationType>(p[2]);
    n.legMm = getU32(p + 3);
    n.peakOffsetMm = static_cast<int16_t>(getU16(p + 7));
    n.sightAtStopMm = getU16(p + 9);
    n.pipeDiameterMm = getU16(p + 11);
    n.turnRadiusEighthD = p[13];
    p += kNodeImageBytes;
  }
  if (checkMap(read) != MapError::None) {
    return ImageError::BadContent;
  }
  map = read;
  return ImageError::None;
}

kernel::FlashString imageErrorName(ImageError error) {
  switch (error) {
    case ImageError::None:
      return PN_FLASH_STRING("none");
    case ImageError::BadMagic:
      return PN_FLASH_STRING("blank or no map image");
    case ImageError::BadVersion:
      return PN_FLASH_STRING("image version unknown");
    case ImageError::BadLength:
      return PN_FLASH_STRING("image length wrong");
    case ImageError::BadCrc:
      return PN_FLASH_STRING("image crc wrong");
    case ImageError::BadContent:
      return PN_FLASH_STRING("image content invalid");
  }
  return PN_FLASH_STRING("?");
}

MapAction runMapCommand(char* line, MissionMap& edit, common::TextBuffer& reply) {
  const char* words[kMaxWords];
  const uint8_t count = common::splitWords(line, words, kMaxWords);
  if (count == 0 || count > kMaxWords || !common::isSameText(words[0], PN_FLASH_STRING("map"))) {
    if (count > kMaxWords && common::isSameText(words[0], PN_FLASH_STRING("map"))) {
      appendError(reply, PN_FLASH_STRING("too many words"));
    }
    return MapAction::None;
  }
  if (count == 1) {
    reply.append(PN_FLASH_STRING("ok map nodes=")).appendUnsigned(edit.count);
    reply.append(PN_FLASH_STRING(" check=")).append(mapErrorName(checkMap(edit)));
    return MapAction::None;
  }
  const char* verb = words[1];
  if (common::isSameText(verb, PN_FLASH_STRING("clear")) && count == 2) {
    edit.count = 0;
    reply.append(PN_FLASH_STRING("ok map nodes=0"));
    return MapAction::Edited;
  }
  if (common::isSameText(verb, PN_FLASH_STRING("default")) && count == 2) {
    defaultMissionMap(edit);
    reply.append(PN_FLASH_STRING("ok map default nodes=")).appendUnsigned(edit.count);
    return MapAction::Default;
  }
  if ((common::isSameText(verb, PN_FLASH_STRING("apply")) ||
       common::isSameText(verb, PN_FLASH_STRING("save"))) &&
      count == 2) {
    const MapError error = checkMap(edit);
    if (error != MapError::None) {
      appendError(reply, PN_FLASH_STRING("map: "));
      reply.append(mapErrorName(error));
      return MapAction::None;
    }
    const bool save = common::isSameText(verb, PN_FLASH_STRING("save"));
    reply
        .append(save ? PN_FLASH_STRING("ok map saved nodes=")
                     : PN_FLASH_STRING("ok map applied nodes="))
        .appendUnsigned(edit.count);
    return save ? MapAction::Save : MapAction::Apply;
  }
  if (!common::isSameText(verb, PN_FLASH_STRING("add"))) {
    appendError(reply, PN_FLASH_STRING("usage: map [clear|default|apply|save|add ...]"));
    return MapAction::None;
  }
  if (count != 9) {
    appendError(reply, PN_FLASH_STRING("usage: map add <rna> <type> <legMm> <peakOffsetMm> "
                                       "<sightMm> <diameterMm> <radiusEighthD>"));
    return MapAction::None;
  }
  if (edit.count >= kMaxMissionNodes) {
    appendError(reply, PN_FLASH_STRING("map full"));
    return MapAction::None;
  }
  MissionNode node;
  uint32_t rna = 0;
  uint32_t leg = 0;
  int32_t offset = 0;
  uint32_t sight = 0;
  uint32_t diameter = 0;
  uint32_t radius = 0;
  if (!parseUnsigned(words[2], 65535U, rna)) {
    appendError(reply, PN_FLASH_STRING("rna is not 0..65535"));
    return MapAction::None;
  }
  if (!parseConfigurationType(words[3], node.type)) {
    appendError(reply, PN_FLASH_STRING("unknown type '"));
    reply.append(words[3]).append('\'');
    return MapAction::None;
  }
  if (!parseUnsigned(words[4], kMaxLegMm, leg) || !parseSigned(words[5], offset) ||
      offset < -32768 || offset > 32767 || !parseUnsigned(words[6], 65535U, sight) ||
      !parseUnsigned(words[7], 65535U, diameter) || !parseUnsigned(words[8], 255U, radius)) {
    appendError(reply, PN_FLASH_STRING("a field is not a whole number in range"));
    return MapAction::None;
  }
  node.rna = static_cast<uint16_t>(rna);
  node.legMm = leg;
  node.peakOffsetMm = static_cast<int16_t>(offset);
  node.sightAtStopMm = static_cast<uint16_t>(sight);
  node.pipeDiameterMm = static_cast<uint16_t>(diameter);
  node.turnRadiusEighthD = static_cast<uint8_t>(radius);
  MapError error = checkNode(node);
  if (error == MapError::None && edit.indexOf(node.rna) >= 0) {
    error = MapError::DuplicateRna;
  }
  if (error != MapError::None) {
    appendError(reply, PN_FLASH_STRING("node: "));
    reply.append(mapErrorName(error));
    return MapAction::None;
  }
  edit.nodes[edit.count] = node;
  ++edit.count;
  reply.append(PN_FLASH_STRING("ok map nodes=")).appendUnsigned(edit.count);
  return MapAction::Edited;
}

}  // namespace robot
