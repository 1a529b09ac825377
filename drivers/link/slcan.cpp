// drivers/link/slcan.cpp — SLCAN (Lawicel ASCII) line parser and formatter (see slcan.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "link/slcan.hpp"

namespace hil {
namespace protocol {
namespace slcan {
namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";

// -1 when `c` is not a hex digit (either case). Inlined: two calls a data byte otherwise.
__attribute__((always_inline)) inline int8_t hexValue(char c) {
  if (c >= '0' && c <= '9') {
    return static_cast<int8_t>(c - '0');
  }
  if (c >= 'A' && c <= 'F') {
    return static_cast<int8_t>(c - 'A' + 10);
  }
  if (c >= 'a' && c <= 'f') {
    return static_cast<int8_t>(c - 'a' + 10);
  }
  return -1;
}

bool allHex(const char* text, uint8_t count) {
  for (uint8_t i = 0; i < count; ++i) {
    if (hexValue(text[i]) < 0) {
      return false;
    }
  }
  return true;
}

}  // namespace

LineKind Parser::bad(LineError error) {
  lastError_ = error;
  if (badLines_ < 0xFFFFU) {
    ++badLines_;
  }
  return LineKind::BadLine;
}

LineKind Parser::feed(uint8_t byte) {
  if (byte == '\r') {
    const LineKind kind = finishLine();
    length_ = 0;
    isOverlong_ = false;
    hasControlCharacter_ = false;
    return kind;
  }
  if (byte == '\n' && length_ == 0 && !isOverlong_ && !hasControlCharacter_) {
    return LineKind::None;  // the LF of a CR LF
  }
  if (byte < 0x20 || byte > 0x7E) {
    hasControlCharacter_ = true;
  } else if (length_ < kMaxLineChars) {
    line_[length_++] = static_cast<char>(byte);
  } else {
    isOverlong_ = true;
  }
  return LineKind::None;
}

LineKind Parser::finishLine() {
  if (hasControlCharacter_) {
    return bad(LineError::ControlCharacter);
  }
  if (isOverlong_) {
    return bad(LineError::Overlong);
  }
  if (length_ == 0) {
    return bad(LineError::Empty);
  }
  const char command = line_[0];
  const uint8_t argChars = static_cast<uint8_t>(length_ - 1);
  const char* args = line_ + 1;
  switch (command) {
    case 't': {
      if (argChars < 4) {
        return bad(LineError::WrongLength);
      }
      if (!allHex(args, 3)) {
        return bad(LineError::NotHexDigit);
      }
      const uint16_t id = static_cast<uint16_t>((hexValue(args[0]) << 8) |
                                                (hexValue(args[1]) << 4) | hexValue(args[2]));
      if (id > 0x7FFU) {
        return bad(LineError::IdTooLarge);
      }
      const char dlcChar = args[3];
      if (dlcChar < '0' || dlcChar > '8') {
        return bad(LineError::BadDlc);
      }
      const uint8_t dlc = static_cast<uint8_t>(dlcChar - '0');
      if (argChars != 4 + 2 * dlc) {
        return bad(LineError::WrongLength);
      }
      // The data bytes checked and converted in one pass (the AVR link parses every line).
      uint8_t data[kMaxDataBytes] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (uint8_t i = 0; i < dlc; ++i) {
        const int8_t high = hexValue(args[4 + 2 * i]);
        const int8_t low = hexValue(args[5 + 2 * i]);
        if (high < 0 || low < 0) {
          return bad(LineError::NotHexDigit);
        }
        data[i] = static_cast<uint8_t>((high << 4) | low);
      }
      if (!isOpen_) {
        return bad(LineError::Closed);
      }
      frame_.id = id;
      frame_.dlc = dlc;
      for (uint8_t i = 0; i < kMaxDataBytes; ++i) {
        frame_.data[i] = data[i];
      }
      ++frames_;
      return LineKind::Frame;
    }
    case 'T':
      return bad(LineError::ExtendedFrame);
    case 'r':
    case 'R':
      return bad(LineError::RemoteFrame);
    case 'O':
    case 'C':
    case 'V':
    case 'N':
    case 'F':
      if (argChars != 0) {
        return bad(LineError::WrongLength);
      }
      if (command == 'O') {
        isOpen_ = true;
        return LineKind::Open;
      }
      if (command == 'C') {
        isOpen_ = false;
        return LineKind::Close;
      }
      return command == 'V' ? LineKind::Version
                            : (command == 'N' ? LineKind::SerialNumber : LineKind::Status);
    case 'S':
      if (argChars != 1) {
        return bad(LineError::WrongLength);
      }
      if (args[0] < '0' || args[0] > '8') {
        return bad(LineError::UnknownCommand);
      }
      return LineKind::Setup;
    case 's':
      if (argChars != 4) {
        return bad(LineError::WrongLength);
      }
      return allHex(args, 4) ? LineKind::Setup : bad(LineError::NotHexDigit);
    case 'M':
    case 'm':
      if (argChars != 8) {
        return bad(LineError::WrongLength);
      }
      return allHex(args, 8) ? LineKind::Setup : bad(LineError::NotHexDigit);
    case 'Z':
      // Timestamps off is the only mode: frames carry none.
      if (argChars != 1) {
        return bad(LineError::WrongLength);
      }
      return args[0] == '0' ? LineKind::Setup : bad(LineError::UnknownCommand);
    default:
      return bad(LineError::UnknownCommand);
  }
}

uint8_t formatFrame(const Frame& frame, char* out) {
  if (frame.id > 0x7FFU || frame.dlc > kMaxDataBytes) {
    return 0;
  }
  uint8_t n = 0;
  out[n++] = 't';
  out[n++] = kHexDigits[(frame.id >> 8) & 0xFU];
  out[n++] = kHexDigits[(frame.id >> 4) & 0xFU];
  out[n++] = kHexDigits[frame.id & 0xFU];
  out[n++] = static_cast<char>('0' + frame.dlc);
  for (uint8_t i = 0; i < frame.dlc; ++i) {
    out[n++] = kHexDigits[frame.data[i] >> 4];
    out[n++] = kHexDigits[frame.data[i] & 0xFU];
  }
  out[n++] = '\r';
  return n;
}

uint8_t reply(LineKind kind, char* out) {
  const char* text = "";
  switch (kind) {
    case LineKind::None:
    case LineKind::Frame:
      return 0;
    case LineKind::BadLine:
      out[0] = kError;
      return 1;
    case LineKind::Version:  // hardware 01, software = the protocol version
      out[0] = 'V';
      out[1] = '0';
      out[2] = '1';
      out[3] = kHexDigits[(kProtocolVersion >> 4) & 0xFU];
      out[4] = kHexDigits[kProtocolVersion & 0xFU];
      out[5] = kOk;
      return 6;
    case LineKind::SerialNumber:
      text = "NPN01";
      break;
    case LineKind::Status:
      text = "F00";
      break;
    case LineKind::Open:
    case LineKind::Close:
    case LineKind::Setup:
      break;
  }
  uint8_t n = 0;
  while (text[n] != '\0') {
    out[n] = text[n];
    ++n;
  }
  out[n++] = kOk;
  return n;
}

}  // namespace slcan
}  // namespace protocol
}  // namespace hil
