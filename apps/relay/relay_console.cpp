// apps/relay/relay_console.cpp — the relay node's console commands (see relay_console.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/relay_console.hpp"

#include "apps/common/line_reader.hpp"

namespace relay {
namespace {

using common::expectWords;

constexpr uint8_t kMaxWords = 7;

// `word` is `keyword` (kept in flash: the relay image has 200 B for constants in SRAM).
bool isWord(const char* word, kernel::FlashString keyword) {
  const char* expected = keyword.address;
  for (;; ++word, ++expected) {
    const char c = kernel::progmemRead(expected);
    if (*word != c) {
      return false;
    }
    if (c == '\0') {
      return true;
    }
  }
}

// An integer in min..max (optional '-', at most 6 digits); otherwise an error naming `what`.
bool parseInteger(const char* word, int32_t min, int32_t max, kernel::FlashString what,
                  common::TextBuffer& reply, int32_t& value) {
  const char* at = word;
  const bool isNegative = *at == '-';
  if (isNegative) {
    ++at;
  }
  int32_t parsed = 0;
  uint8_t digits = 0;
  for (; *at >= '0' && *at <= '9' && digits < 7; ++at, ++digits) {
    parsed = parsed * 10 + (*at - '0');
  }
  if (digits == 0 || digits > 6 || *at != '\0') {
    reply.append(PN_FLASH_STRING("error: "))
        .append(what)
        .append(PN_FLASH_STRING(" '"))
        .append(word);
    reply.append(PN_FLASH_STRING("' is not an integer"));
    return false;
  }
  parsed = isNegative ? -parsed : parsed;
  if (parsed < min || parsed > max) {
    reply.append(PN_FLASH_STRING("error: ")).append(what).append(' ').append(word);
    reply.append(PN_FLASH_STRING(" is outside "))
        .appendSigned(min)
        .append(PN_FLASH_STRING(".."))
        .appendSigned(max);
    return false;
  }
  value = parsed;
  return true;
}

int8_t hexValue(char c) {
  if (c >= '0' && c <= '9') {
    return static_cast<int8_t>(c - '0');
  }
  if (c >= 'a' && c <= 'f') {
    return static_cast<int8_t>(c - 'a' + 10);
  }
  if (c >= 'A' && c <= 'F') {
    return static_cast<int8_t>(c - 'A' + 10);
  }
  return -1;
}

void appendDraft(const RelayConfig& draft, common::TextBuffer& reply) {
  reply.append(PN_FLASH_STRING("ok relay"));
  reply.appendField(PN_FLASH_STRING("rna"), draft.rna);
  reply.appendField(PN_FLASH_STRING("phase"), draft.command.phase);
  reply.append(PN_FLASH_STRING(" speed_mmps=")).appendSigned(draft.command.speedMmps);
  reply.appendField(PN_FLASH_STRING("angle_deg"), draft.command.turnAngleDeg);
  reply.append(PN_FLASH_STRING(" azimuth_deg=")).appendSigned(draft.command.turnAzimuthDeg);
  reply.appendField(PN_FLASH_STRING("diameter_mm"), draft.command.pipeDiameterMm);
  reply.appendField(PN_FLASH_STRING("radius_eighth_d"), draft.command.turnRadiusEighthD);
  reply.append(PN_FLASH_STRING(" check=")).append(configStatusName(checkConfig(draft)));
}

ConsoleAction runCommand(const char* const* words, uint8_t count, RelayConfig& draft,
                         common::TextBuffer& reply) {
  session::MotionCommandBody next = {};
  const char* verb = words[0];
  if (isWord(verb, PN_FLASH_STRING("idle")) || isWord(verb, PN_FLASH_STRING("hold"))) {
    if (!expectWords(count, 1, PN_FLASH_STRING("relay cmd idle|hold"), reply)) {
      return ConsoleAction::None;
    }
    next.phase = isWord(verb, PN_FLASH_STRING("idle")) ? 0 : 2;
  } else if (isWord(verb, PN_FLASH_STRING("track"))) {
    int32_t speed = 0;
    if (!expectWords(count, 2, PN_FLASH_STRING("relay cmd track <mm/s>"), reply) ||
        !parseInteger(words[1], -1500, 1500, PN_FLASH_STRING("speed"), reply, speed)) {
      return ConsoleAction::None;
    }
    next.phase = 1;
    next.speedMmps = static_cast<int16_t>(speed);
  } else if (isWord(verb, PN_FLASH_STRING("turn"))) {
    int32_t angle = 0;
    int32_t azimuth = 0;
    int32_t diameter = 0;
    int32_t radius = 0;
    if (!expectWords(count, 5, PN_FLASH_STRING("relay cmd turn <deg> <azimuth deg> <mm> <D/8>"),
                     reply) ||
        !parseInteger(words[1], 1, 180, PN_FLASH_STRING("angle"), reply, angle) ||
        !parseInteger(words[2], -180, 180, PN_FLASH_STRING("azimuth"), reply, azimuth) ||
        !parseInteger(words[3], 200, 600, PN_FLASH_STRING("diameter"), reply, diameter) ||
        !parseInteger(words[4], 4, 63, PN_FLASH_STRING("radius"), reply, radius)) {
      return ConsoleAction::None;
    }
    next.phase = 3;
    next.turnAngleDeg = static_cast<uint8_t>(angle);
    next.turnAzimuthDeg = static_cast<int16_t>(azimuth);
    next.pipeDiameterMm = static_cast<uint16_t>(diameter);
    next.turnRadiusEighthD = static_cast<uint8_t>(radius);
  } else {
    reply.append(PN_FLASH_STRING("error: unknown command kind '")).append(verb);
    reply.append(PN_FLASH_STRING("' (idle|hold|track|turn)"));
    return ConsoleAction::None;
  }
  draft.command = next;
  appendDraft(draft, reply);
  return ConsoleAction::Edited;
}

}  // namespace

bool parseKey(const char* text, session::Key& key) {
  session::Key parsed = {};
  for (uint8_t i = 0; i < 2 * session::kKeyBytes; ++i) {
    const int8_t digit = hexValue(text[i]);  // stops at the NUL: it is no hex digit
    if (digit < 0) {
      return false;
    }
    parsed.bytes[i / 2] = static_cast<uint8_t>((parsed.bytes[i / 2] << 4) | digit);
  }
  if (text[2 * session::kKeyBytes] != '\0') {
    return false;
  }
  key = parsed;
  return true;
}

ConsoleAction runConsoleCommand(char* line, RelayConfig& draft, common::TextBuffer& reply) {
  const char* words[kMaxWords] = {};
  const uint8_t count = common::splitWords(line, words, kMaxWords);
  if (count == 0 || !isWord(words[0], PN_FLASH_STRING("relay"))) {
    reply.append(PN_FLASH_STRING("error: unknown command '"));
    if (count != 0) {
      reply.append(words[0]);
    }
    reply.append(PN_FLASH_STRING("' (commands: relay rna|cmd|key|save|service)"));
    return ConsoleAction::None;
  }
  if (count > kMaxWords - 1 && !isWord(words[1], PN_FLASH_STRING("cmd"))) {
    reply.append(PN_FLASH_STRING("error: too many words"));
    return ConsoleAction::None;
  }
  if (count == 1) {
    appendDraft(draft, reply);
    return ConsoleAction::Show;
  }
  const char* verb = words[1];
  if (isWord(verb, PN_FLASH_STRING("rna"))) {
    int32_t rna = 0;
    if (!expectWords(count, 3, PN_FLASH_STRING("relay rna <1..65534>"), reply) ||
        !parseInteger(words[2], 1, 65534, PN_FLASH_STRING("rna"), reply, rna)) {
      return ConsoleAction::None;
    }
    draft.rna = static_cast<uint16_t>(rna);
    appendDraft(draft, reply);
    return ConsoleAction::Edited;
  }
  if (isWord(verb, PN_FLASH_STRING("cmd"))) {
    if (count < 3 || count > kMaxWords) {
      reply.append(PN_FLASH_STRING("error: usage: relay cmd idle|hold|track|turn ..."));
      return ConsoleAction::None;
    }
    return runCommand(words + 2, static_cast<uint8_t>(count - 2), draft, reply);
  }
  if (isWord(verb, PN_FLASH_STRING("key"))) {
    if (!expectWords(count, 3, PN_FLASH_STRING("relay key <32 hex digits>"), reply)) {
      return ConsoleAction::None;
    }
    if (!parseKey(words[2], draft.key)) {
      reply.append(PN_FLASH_STRING("error: a key is exactly 32 hex digits"));
      return ConsoleAction::None;
    }
    reply.append(PN_FLASH_STRING("ok key set"));  // never echoed
    return ConsoleAction::Edited;
  }
  if (isWord(verb, PN_FLASH_STRING("save"))) {
    if (!expectWords(count, 2, PN_FLASH_STRING("relay save"), reply)) {
      return ConsoleAction::None;
    }
    const ConfigStatus status = checkConfig(draft);
    if (status != ConfigStatus::Ok) {
      reply.append(PN_FLASH_STRING("error: not saved: ")).append(configStatusName(status));
      return ConsoleAction::None;
    }
    draft.isInServiceAtBoot = true;
    reply.append(PN_FLASH_STRING("ok saving"));
    return ConsoleAction::Save;
  }
  if (isWord(verb, PN_FLASH_STRING("service"))) {
    const bool isOn = count == 3 && isWord(words[2], PN_FLASH_STRING("on"));
    const bool isOff = count == 3 && isWord(words[2], PN_FLASH_STRING("off"));
    if (!isOn && !isOff) {
      reply.append(PN_FLASH_STRING("error: usage: relay service on|off"));
      return ConsoleAction::None;
    }
    reply.append(isOn ? PN_FLASH_STRING("ok service on") : PN_FLASH_STRING("ok service off"));
    return isOn ? ConsoleAction::ServiceOn : ConsoleAction::ServiceOff;
  }
  reply.append(PN_FLASH_STRING("error: unknown relay command '")).append(verb);
  reply.append(PN_FLASH_STRING("' (rna|cmd|key|save|service)"));
  return ConsoleAction::None;
}

}  // namespace relay
