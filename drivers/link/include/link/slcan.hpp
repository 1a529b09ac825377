// drivers/link/include/link/slcan.hpp — SLCAN (Lawicel ASCII) framing of the HIL frames: a strict
// byte-at-a-time line parser and the line formatter, for a UART, a serial device or a pty.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "link/frames.hpp"

// Firmware-safe C++14 (no heap, no STL); feed() does a bounded amount of work per byte, so a
// receive ISR or a task may call it. Contract: docs/protocol.md, "SLCAN".

namespace hil {
namespace protocol {
namespace slcan {

/// Longest line taken, terminator excluded: "t" + 3 id digits + DLC + 16 data digits = 21.
constexpr uint8_t kMaxLineChars = 21;
/// Longest line formatFrame() writes, the CR included.
constexpr uint8_t kMaxFrameLineBytes = kMaxLineChars + 1;
/// The replies: OK is a bare CR, an error is BEL (Lawicel).
constexpr char kOk = '\r';
constexpr char kError = '\a';

/// What a line was.
enum class LineKind : uint8_t {
  None,     ///< no complete line yet
  Frame,    ///< a `tIIIL...` data frame, in frame() (no reply on success)
  Open,     ///< `O`: the channel opens (reply: OK)
  Close,    ///< `C`: the channel closes (reply: OK)
  Setup,    ///< `S0`..`S8`, `sxxyy`, `Z0`, `M`/`m` + 8 hex digits: taken, no effect (reply: OK)
  Version,  ///< `V`: hardware and software version (reply: versionReply())
  SerialNumber,  ///< `N`: the serial number (reply: "N" + 4 characters)
  Status,        ///< `F`: the status flags (reply: "F00")
  BadLine,       ///< anything else: counted, reply BEL
};

/// Why a line was bad (the last one is kept for diagnosis).
enum class LineError : uint8_t {
  None,
  Empty,             ///< a CR with nothing before it
  UnknownCommand,    ///< a first character SLCAN does not define (or one this link refuses)
  NotHexDigit,       ///< a character where a hex digit belongs
  IdTooLarge,        ///< an 11-bit id above 0x7FF
  BadDlc,            ///< a DLC digit outside 0..8
  WrongLength,       ///< more or fewer characters than the command needs
  Overlong,          ///< more than kMaxLineChars before the CR: the line is dropped whole
  ControlCharacter,  ///< a byte outside printable ASCII (LF alone is ignored, for CR LF)
  ExtendedFrame,     ///< `T` (29-bit): the HIL protocol has 11-bit ids only
  RemoteFrame,       ///< `r`/`R`: the HIL protocol sends no remote frames
  Closed,            ///< a frame while the channel is closed (before `O` or after `C`)
};

/// One side's SLCAN line parser. Feed it every received byte; a CR ends a line.
class Parser {
 public:
  /// Takes one byte. Returns the kind of the line it ended, or None. After Frame, frame()
  /// holds the frame until the next feed(). Bad lines are counted and never half applied.
  LineKind feed(uint8_t byte);

  const Frame& frame() const { return frame_; }
  bool isOpen() const { return isOpen_; }
  /// Lets frames through without an `O` first (a link whose other side never opens it).
  void setOpen(bool isOpen) { isOpen_ = isOpen; }
  uint16_t badLines() const { return badLines_; }  ///< saturating
  uint16_t frames() const { return frames_; }      ///< frames taken (wraps)
  LineError lastError() const { return lastError_; }

 private:
  LineKind finishLine();
  LineKind bad(LineError error);

  char line_[kMaxLineChars];
  uint8_t length_ = 0;
  bool isOverlong_ = false;
  bool hasControlCharacter_ = false;
  bool isOpen_ = false;
  uint16_t badLines_ = 0;
  uint16_t frames_ = 0;
  LineError lastError_ = LineError::None;
  Frame frame_ = {0, 0, {0, 0, 0, 0, 0, 0, 0, 0}};
};

/// Writes `frame` as `tIIIL<data>\r` (upper-case hex) into `out` (at least kMaxFrameLineBytes).
/// Returns the bytes written, 0 if the frame cannot be sent (id above 0x7FF or DLC above 8).
uint8_t formatFrame(const Frame& frame, char* out);

/// The reply a parsed line asks for, written into `out` (at least 8 bytes), CR or BEL included;
/// returns its length (0: none, a frame taken).
uint8_t reply(LineKind kind, char* out);

}  // namespace slcan
}  // namespace protocol
}  // namespace hil
