// apps/session/boot_counter.cpp — the CRC the boot counter and the relay configuration use.
// SPDX-License-Identifier: Apache-2.0
#include "apps/session/boot_counter.hpp"

namespace session {

uint16_t crc16Ccitt(const uint8_t* bytes, uint16_t length) {
  uint16_t crc = 0xFFFF;
  for (uint16_t i = 0; i < length; ++i) {
    crc ^= static_cast<uint16_t>(bytes[i]) << 8;
    for (uint8_t bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000) != 0 ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                                : static_cast<uint16_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace session
