// apps/session/boot_counter.hpp — the robot's boot number, kept in EEPROM and advanced at every
// start: it names the robot's measurements (boot, sequence) and floors its command counters, so
// it must never repeat (docs/radio-session.md). Two slots written alternately survive a write cut
// short by a reset.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

namespace session {

enum class BootCounterStatus : uint8_t {
  Advanced = 0,  ///< the stored number + 1
  FirstBoot,     ///< both slots erased (0xFF): starts at 1
  Lost,          ///< neither slot valid and not erased: starts at 1, and old commands recorded
                 ///< before could be replayed — the caller reports it (e.g. refuses to run)
  StorageError,  ///< the storage refused the read or the write
};

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF): "123456789" gives 0x29B1.
uint16_t crc16Ccitt(const uint8_t* bytes, uint16_t length);

/// `Storage` as relay::ConfigStore's: read(address, out, length), update(address, data, length)
/// (update may finish later; the slot image waits here).
template <typename Storage>
class BootCounter {
 public:
  /// Slot bytes: 'B', 'N', number (little-endian), CRC-16 of the first four.
  static constexpr uint8_t kSlotBytes = 6;

  BootCounter(Storage& storage, uint16_t address) : storage_(storage), address_(address) {}

  /// Reads the newest valid slot, stores number + 1 into the other one and returns it in
  /// `bootId`. Call once at start, before the first packet.
  BootCounterStatus advance(uint16_t& bootId) {
    uint8_t slots[2][kSlotBytes];
    if (!storage_.read(address_, slots[0], kSlotBytes) ||
        !storage_.read(static_cast<uint16_t>(address_ + kSlotBytes), slots[1], kSlotBytes)) {
      return BootCounterStatus::StorageError;
    }
    uint16_t numbers[2] = {0, 0};
    const bool isValid[2] = {decode(slots[0], numbers[0]), decode(slots[1], numbers[1])};
    BootCounterStatus status = BootCounterStatus::Advanced;
    uint8_t target = 0;
    uint16_t next = 1;
    if (isValid[0] || isValid[1]) {
      // The newer of two valid slots in serial order (the number wraps after 65535 boots).
      const uint8_t newest =
          !isValid[1]
              ? 0
              : (!isValid[0] ? 1
                             : (static_cast<uint16_t>(numbers[1] - numbers[0]) < 0x8000u ? 1 : 0));
      next = static_cast<uint16_t>(numbers[newest] + 1);
      target = static_cast<uint8_t>(1 - newest);
    } else {
      status = isErased(slots[0]) && isErased(slots[1]) ? BootCounterStatus::FirstBoot
                                                        : BootCounterStatus::Lost;
    }
    encode(next, image_);
    if (!storage_.update(static_cast<uint16_t>(address_ + target * kSlotBytes), image_,
                         kSlotBytes)) {
      return BootCounterStatus::StorageError;
    }
    bootId = next;
    return status;
  }

 private:
  static bool isErased(const uint8_t* slot) {
    for (uint8_t i = 0; i < kSlotBytes; ++i) {
      if (slot[i] != 0xFF) {
        return false;
      }
    }
    return true;
  }
  static bool decode(const uint8_t* slot, uint16_t& number) {
    const uint16_t crc = static_cast<uint16_t>(slot[4] | (slot[5] << 8));
    if (slot[0] != 'B' || slot[1] != 'N' || crc16Ccitt(slot, 4) != crc) {
      return false;
    }
    number = static_cast<uint16_t>(slot[2] | (slot[3] << 8));
    return true;
  }
  static void encode(uint16_t number, uint8_t* slot) {
    slot[0] = 'B';
    slot[1] = 'N';
    slot[2] = static_cast<uint8_t>(number);
    slot[3] = static_cast<uint8_t>(number >> 8);
    const uint16_t crc = crc16Ccitt(slot, 4);
    slot[4] = static_cast<uint8_t>(crc);
    slot[5] = static_cast<uint8_t>(crc >> 8);
  }

  Storage& storage_;
  uint16_t address_;
  uint8_t image_[kSlotBytes] = {};
};

}  // namespace session
