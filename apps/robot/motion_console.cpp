// apps/robot/motion_console.cpp — the robot's console commands (see motion_console.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/motion_console.hpp"

#include "apps/common/line_reader.hpp"

namespace robot {
namespace {

using common::expectWords;

constexpr float kRadPerDeg = 3.14159265f / 180.0f;
constexpr float kDegPerRad = 180.0f / 3.14159265f;
constexpr uint8_t kMaxWords = 6;

void appendCommand(common::TextBuffer& reply, const MotionCommand& command,
                   const TurnGeometry& geometry) {
  reply.append(PN_FLASH_STRING("ok motion phase="))
      .appendUnsigned(static_cast<uint8_t>(command.phase));
  if (command.phase == MotionPhase::TrackSpeed) {
    reply.append(PN_FLASH_STRING(" speed_mps=")).appendDecimal(command.speedMps, 3);
  } else if (command.phase == MotionPhase::Turn) {
    reply.append(PN_FLASH_STRING(" angle_deg="))
        .appendDecimal(command.turnAngleRad * kDegPerRad, 1);
    reply.append(PN_FLASH_STRING(" azimuth_deg="))
        .appendDecimal(command.turnAzimuthRad * kDegPerRad, 1);
    reply.append(PN_FLASH_STRING(" diameter_mm="))
        .appendDecimal(geometry.pipeDiameterM * 1000.0f, 0);
    reply.append(PN_FLASH_STRING(" radius_d=")).appendDecimal(geometry.turnRadiusDiameters, 3);
  }
}

// `word` as a number in min..max; otherwise an error naming `what`.
bool parseInRange(const char* word, float min, float max, kernel::FlashString what,
                  common::TextBuffer& reply, float& value) {
  float parsed = 0.0f;
  if (!common::parseDecimal(word, parsed)) {
    reply.append(PN_FLASH_STRING("error: "))
        .append(what)
        .append(PN_FLASH_STRING(" '"))
        .append(word);
    reply.append(PN_FLASH_STRING("' is not a number"));
    return false;
  }
  if (parsed < min || parsed > max) {
    reply.append(PN_FLASH_STRING("error: ")).append(what).append(' ').append(word);
    reply.append(PN_FLASH_STRING(" is outside "));
    reply.appendDecimal(min, 1).append(PN_FLASH_STRING("..")).appendDecimal(max, 1);
    return false;
  }
  value = parsed;
  return true;
}

}  // namespace

bool runConsoleCommand(char* line, MotionCommand& command, TurnGeometry& geometry,
                       common::TextBuffer& reply) {
  const char* words[kMaxWords] = {};
  const uint8_t count = common::splitWords(line, words, kMaxWords);
  if (count == 0 || !common::isSameText(words[0], PN_FLASH_STRING("motion"))) {
    reply.append(PN_FLASH_STRING("error: unknown command '")).append(count == 0 ? "" : words[0]);
    reply.append(PN_FLASH_STRING("' (commands: motion track|hold|idle|turn)"));
    return false;
  }
  if (count == 1) {
    appendCommand(reply, command, geometry);
    return false;
  }
  const char* verb = words[1];
  MotionCommand next = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  TurnGeometry nextGeometry = geometry;
  if (common::isSameText(verb, PN_FLASH_STRING("track"))) {
    if (!expectWords(count, 3, PN_FLASH_STRING("motion track <m/s>"), reply) ||
        !parseInRange(words[2], -1.5f, 1.5f, PN_FLASH_STRING("speed"), reply, next.speedMps)) {
      return false;
    }
    next.phase = MotionPhase::TrackSpeed;
  } else if (common::isSameText(verb, PN_FLASH_STRING("hold"))) {
    if (!expectWords(count, 2, PN_FLASH_STRING("motion hold"), reply)) {
      return false;
    }
    next.phase = MotionPhase::HoldStill;
  } else if (common::isSameText(verb, PN_FLASH_STRING("idle"))) {
    if (!expectWords(count, 2, PN_FLASH_STRING("motion idle"), reply)) {
      return false;
    }
  } else if (common::isSameText(verb, PN_FLASH_STRING("turn"))) {
    // The fitting's geometry is part of a turn: one run on the previous fitting's would be a
    // silent mistake (docs/control.md, "Turn generator").
    float angleDeg = 0.0f;
    float azimuthDeg = 0.0f;
    float diameterMm = 0.0f;
    if (!expectWords(count, 6,
                     PN_FLASH_STRING("motion turn <angleDeg> <azimuthDeg> <diameterMm> <radiusD>"),
                     reply) ||
        !parseInRange(words[2], 0.0f, 180.0f, PN_FLASH_STRING("angle"), reply, angleDeg) ||
        !parseInRange(words[3], -180.0f, 180.0f, PN_FLASH_STRING("azimuth"), reply, azimuthDeg) ||
        !parseInRange(words[4], kMinPipeDiameterMm, kMaxPipeDiameterMm, PN_FLASH_STRING("diameter"),
                      reply, diameterMm) ||
        !parseInRange(words[5], kMinTurnRadiusEighthD * 0.125f, kMaxTurnRadiusEighthD * 0.125f,
                      PN_FLASH_STRING("radius"), reply, nextGeometry.turnRadiusDiameters)) {
      return false;
    }
    next.phase = MotionPhase::Turn;
    next.turnAngleRad = angleDeg * kRadPerDeg;
    next.turnAzimuthRad = azimuthDeg * kRadPerDeg;
    nextGeometry.pipeDiameterM = diameterMm * 0.001f;
  } else {
    reply.append(PN_FLASH_STRING("error: unknown motion command '")).append(verb);
    reply.append(PN_FLASH_STRING("' (track|hold|idle|turn)"));
    return false;
  }
  command = next;
  geometry = nextGeometry;
  appendCommand(reply, command, geometry);
  return true;
}

}  // namespace robot
