// kernel/reset_cause.cpp — reset-cause names for the boot banner.
// SPDX-License-Identifier: Apache-2.0
#include "kernel/reset_cause.hpp"

#include "kernel/progmem.hpp"

namespace kernel {
namespace {

void appendText(FlashString text, char* out, uint8_t capacity, uint8_t& length) {
  const char* cursor = text.address;
  for (char c = progmemRead(cursor); c != '\0' && length + 1 < capacity;
       c = progmemRead(++cursor)) {
    out[length++] = c;
  }
}

// The name of MCUSR bit `bit` (kResetFlag = 1 << bit), in flash: the names and their table cost
// no SRAM (they were 64 B of it).
FlashString nameOfBit(uint8_t bit) {
  if (bit == 0) {
    return PN_FLASH_STRING("power-on");
  }
  if (bit == 1) {
    return PN_FLASH_STRING("external");
  }
  if (bit == 2) {
    return PN_FLASH_STRING("brown-out");
  }
  if (bit == 3) {
    return PN_FLASH_STRING("watchdog");
  }
  return PN_FLASH_STRING("jtag");
}

static_assert(kResetPowerOn == 1U << 0 && kResetExternal == 1U << 1 && kResetBrownOut == 1U << 2 &&
                  kResetWatchdog == 1U << 3 && kResetJtag == 1U << 4,
              "nameOfBit() names the flags by their bit");

}  // namespace

uint8_t formatResetCause(uint8_t flags, char* out, uint8_t capacity) {
  uint8_t length = 0;
  for (uint8_t bit = 0; bit < 5; ++bit) {
    if ((flags & (1U << bit)) != 0) {
      if (length != 0) {
        appendText(PN_FLASH_STRING("+"), out, capacity, length);
      }
      appendText(nameOfBit(bit), out, capacity, length);
    }
  }
  if (length == 0) {
    appendText(PN_FLASH_STRING("none"), out, capacity, length);
  }
  out[length] = '\0';
  return length;
}

}  // namespace kernel
