// apps/common/device_health.hpp — device health in the banner and status lines.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "apps/common/text_buffer.hpp"
#include "drivers/device_health.hpp"

namespace common {

/// Appends " name=ok" or " name=absent(2)" (the code is the driver's error).
/// `name` in flash: PN_FLASH_STRING("radio").
inline void appendDeviceStatus(TextBuffer& out, kernel::FlashString name,
                               drivers::DeviceStatus status) {
  out.append(' ').append(name).append('=');
  // drivers::deviceHealthName()'s words, kept in flash.
  switch (status.health) {
    case drivers::DeviceHealth::Ok:
      out.append(PN_FLASH_STRING("ok"));
      break;
    case drivers::DeviceHealth::Absent:
      out.append(PN_FLASH_STRING("absent"));
      break;
    case drivers::DeviceHealth::Fault:
      out.append(PN_FLASH_STRING("fault"));
      break;
    case drivers::DeviceHealth::Unknown:
      out.append(PN_FLASH_STRING("unknown"));
      break;
  }
  if (status.health == drivers::DeviceHealth::Absent ||
      status.health == drivers::DeviceHealth::Fault) {
    out.append('(').appendUnsigned(status.errorCode).append(')');
  }
}

}  // namespace common
