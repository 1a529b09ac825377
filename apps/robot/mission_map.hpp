// apps/robot/mission_map.hpp — the robot's mission map (seed paper eq. 17, Algorithm 1): the
// relay nodes' RNAs in route order, each with its fitting's configuration type, the odometry
// length of the leg that ends at its stop point, and what the stop estimator and the turn need;
// a compiled-in default, a console form and an EEPROM image with version and CRC.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/text_buffer.hpp"
#include "kernel/progmem.hpp"

namespace robot {

/// What a fitting is to the robot passing it (the order of hil::sim::ConfigurationType).
enum class ConfigurationType : uint8_t {
  Bend45 = 0,
  Bend90 = 1,
  Bend135 = 2,
  TeeRun = 3,     ///< straight through a T-junction: stop beneath the node
  TeeBranch = 4,  ///< turn 90 deg into a T's branch: stop at the inlet
  WyeRun = 5,     ///< straight through a wye: stop beneath the node
  WyeBranch = 6,  ///< turn 45 deg into a wye's branch: stop at the inlet
  End = 7,        ///< the end of the route (a cap): the mission's last node
};
constexpr uint8_t kConfigurationTypeCount = 8;

/// "bend45", "bend90", "bend135", "teeRun", "teeBranch", "wyeRun", "wyeBranch", "end" (the
/// scenario files' spelling).
kernel::FlashString configurationName(ConfigurationType type);
/// The name's type; false when `name` is none of them.
bool parseConfigurationType(const char* name, ConfigurationType& type);
/// The turn a configuration asks for, deg (0 for the runs and the end).
uint8_t configurationTurnDeg(ConfigurationType type);
/// The robot can drive straight on past the node (the run of a tee or wye continues beyond it):
/// the stop estimator may pass under the node, find its RSS peak and come back.
bool isPassable(ConfigurationType type);
/// The robot goes straight through this node without a turn.
bool isStraightThrough(ConfigurationType type);

/// One relay node of the map. Distances in mm as integers: the console and the EEPROM image
/// hold exactly these values.
struct MissionNode {
  uint16_t rna;  ///< relay node address, 1..65535, unique in the map
  ConfigurationType type;
  uint32_t legMm;             ///< odometry from the previous stop point (or the start) to this
                              ///< node's stop point, 100..2000000 mm (2 km)
  int16_t peakOffsetMm;       ///< where the RSS peaks (beneath the antenna) minus the stop
                              ///< point, along the pipe, -2000..2000 mm (a tee branch: +D/2)
  uint16_t sightAtStopMm;     ///< rangefinder reading expected at the stop point (a bend's
                              ///< outer wall, a cap), 0 = none usable, else 50..2000 mm
  uint16_t pipeDiameterMm;    ///< inner diameter at the fitting, 200..600 mm
  uint8_t turnRadiusEighthD;  ///< centreline radius of the turn, eighths of D, 4..63 (0: none)
};

/// At most this many relay nodes on one mission (the long mission has 10).
constexpr uint8_t kMaxMissionNodes = 16;

struct MissionMap {
  uint8_t count;
  MissionNode nodes[kMaxMissionNodes];

  /// Index of `rna` in the map, or -1 (Algorithm 1).
  int8_t indexOf(uint16_t rna) const;
};

/// Why a map or one node of it is not acceptable.
enum class MapError : uint8_t {
  None = 0,
  Empty,             ///< no node
  TooManyNodes,      ///< more than kMaxMissionNodes
  ZeroRna,           ///< RNA 0 is the robot's own address
  DuplicateRna,      ///< two nodes with one RNA
  LegOutOfRange,     ///< legMm outside 100..2000000
  OffsetOutOfRange,  ///< peakOffsetMm outside -2000..2000
  SightOutOfRange,   ///< sightAtStopMm neither 0 nor 50..2000
  DiameterOutOfRange,
  RadiusOutOfRange,  ///< a turning node without a radius in 4..63, or a straight one with one
  EndNotLast,        ///< an `end` node before the last place
};

/// The node's own checks (not the uniqueness of its RNA).
MapError checkNode(const MissionNode& node);
/// Every node's checks, RNA uniqueness, the end only last, 1..kMaxMissionNodes nodes.
MapError checkMap(const MissionMap& map);
kernel::FlashString mapErrorName(MapError error);

/// The compiled-in map: hil/scenarios/mission-network.yaml's route (a test checks it against
/// the scenario's network).
void defaultMissionMap(MissionMap& map);

// ---- EEPROM image ---------------------------------------------------------------------------

/// Image layout: 'P' 'M' magic, version, count, then count packed nodes of kNodeImageBytes,
/// then the CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF) of all bytes before it, big-endian.
constexpr uint8_t kMapImageVersion = 1;
constexpr uint8_t kNodeImageBytes = 14;
constexpr uint16_t kMapImageMaxBytes = 4 + kMaxMissionNodes * kNodeImageBytes + 2;

uint16_t crc16Ccitt(const uint8_t* data, uint16_t length);

/// Writes the image of a checked map into `out` (kMapImageMaxBytes). Returns its length.
uint16_t serialiseMap(const MissionMap& map, uint8_t* out);

enum class ImageError : uint8_t { None = 0, BadMagic, BadVersion, BadLength, BadCrc, BadContent };
kernel::FlashString imageErrorName(ImageError error);

/// Reads an image of `length` bytes. On any error `map` is unchanged.
ImageError deserialiseMap(const uint8_t* image, uint16_t length, MissionMap& map);

/// Where the map in force came from.
enum class MapSource : uint8_t { Default = 0, Eeprom = 1, Console = 2 };

/// The map kept in EEPROM through `Storage`: static bool read(address, uint8_t* out, length)
/// and static bool update(address, const uint8_t* data, length) (avr::Eeprom's, or a RAM fake).
/// An update is asynchronous on the AVR: the image buffer lives in this object until it is done.
template <typename Storage, uint16_t kAddress = 0>
class MissionMapStore {
 public:
  /// Loads the stored map into `map`; a blank or corrupt image leaves the compiled-in default in
  /// `map` and says why (`error`). Returns where the map came from.
  MapSource load(MissionMap& map, ImageError& error) {
    uint8_t header[4];
    error = ImageError::BadMagic;
    if (Storage::read(kAddress, header, 4)) {
      uint16_t length = static_cast<uint16_t>(4 + header[3] * kNodeImageBytes + 2);
      if (length > kMapImageMaxBytes) {
        length = kMapImageMaxBytes;
      }
      if (Storage::read(kAddress, image_, length)) {
        error = deserialiseMap(image_, length, map);
      }
    }
    if (error == ImageError::None) {
      return MapSource::Eeprom;
    }
    defaultMissionMap(map);
    return MapSource::Default;
  }

  /// Starts writing `map` (checked first). False when the map is bad or the storage is busy.
  bool save(const MissionMap& map) {
    if (checkMap(map) != MapError::None) {
      return false;
    }
    const uint16_t length = serialiseMap(map, image_);
    return Storage::update(kAddress, image_, length);
  }

 private:
  uint8_t image_[kMapImageMaxBytes];
};

// ---- Console form ---------------------------------------------------------------------------

/// What a `map` console line asks the app to do after runMapCommand().
enum class MapAction : uint8_t {
  None = 0,  ///< a reply only (show, or an error)
  Edited,    ///< the edit buffer changed (not yet in force)
  Apply,     ///< put the edit buffer in force (it passed checkMap)
  Save,      ///< put it in force and write it to EEPROM (it passed checkMap)
  Default,   ///< the compiled-in map was copied into the edit buffer
};

/// Runs one console line (split in place) against the edit buffer `edit`:
///   map clear                                   empty the edit buffer
///   map add <rna> <type> <legMm> <peakOffsetMm> <sightMm> <diameterMm> <radiusEighthD>
///                                               append a node (checked on its own)
///   map default                                 the compiled-in map into the buffer
///   map apply | map save                        check the whole buffer, then Apply / Save
///   map                                         the buffer's node count and first error
/// The reply is "ok map ..." or "error: ..." naming what was wrong; on an error `edit` is as it
/// was. `line` not starting with the word `map` returns None with an empty reply.
MapAction runMapCommand(char* line, MissionMap& edit, common::TextBuffer& reply);

}  // namespace robot
