// apps/common/eeprom_storage.hpp — the storage interface the apps' configuration stores take
// (relay::ConfigStore, session::BootCounter, the robot's mission map) over a board's EEPROM
// (board::Eeprom: avr::Eeprom on the Megas, host::FakeEeprom on the native board). Writes finish
// in the background: the app calls Eeprom::poll() from a task.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace common {

template <typename Eeprom>
struct EepromStorage {
  bool read(uint16_t address, uint8_t* out, uint16_t length) {
    return Eeprom::read(address, out, length);
  }
  bool update(uint16_t address, const uint8_t* data, uint16_t length) {
    return Eeprom::update(address, data, length);
  }
};

}  // namespace common
