// apps/relay/avr_eeprom_storage.hpp — ConfigStore's storage over the ATmega2560 EEPROM
// (drivers/avr/eeprom.hpp): AVR images only. The app calls avr::Eeprom::poll() from a task.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "drivers/avr/eeprom.hpp"

namespace relay {

struct AvrEepromStorage {
  bool read(uint16_t address, uint8_t* out, uint16_t length) {
    return avr::Eeprom::read(address, out, length);
  }
  bool update(uint16_t address, const uint8_t* data, uint16_t length) {
    return avr::Eeprom::update(address, data, length);
  }
};

}  // namespace relay
