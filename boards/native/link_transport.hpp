// boards/native/link_transport.hpp — the native board's rig link over a wire: SLCAN on a
// pseudo-terminal or serial device, or a SocketCAN raw socket, with the firmware paced by the
// rig's TimeSync frames (lock-step) and a link watchdog that cuts the motors when they stop.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include <memory>
#include <string>

#include "link/frames.hpp"

namespace board {
namespace link {

/// A frame transport. Host code (the native board only).
class Transport {
 public:
  virtual ~Transport() = default;
  /// Queues one frame; flush() writes what is queued. False: the link is broken.
  virtual bool send(const hil::protocol::Frame& frame) = 0;
  virtual bool flush() = 0;
  /// Waits at most `timeoutMs` of wall time for one frame: 1 = `frame` filled, 0 = none came,
  /// -1 = the link is broken.
  virtual int receive(hil::protocol::Frame& frame, int timeoutMs) = 0;
  /// Lines or frames refused below the frame codec (bad SLCAN lines).
  virtual uint32_t transportErrors() const { return 0; }
  /// What a user passes to reach the other end (the pty's path), for the start-up line.
  virtual std::string peerName() const = 0;
};

/// Opens `spec`: "slcan:pty", "slcan:DEVICE[@BAUD]" or "socketcan:IFACE". On failure returns
/// null with `error` saying why (no such device, no AF_CAN in this kernel, no such interface).
std::unique_ptr<Transport> openTransport(const std::string& spec, std::string& error);

/// Wall time the firmware waits for the rig's first TimeSync, and for each next one in
/// lock-step, before it calls the link lost and runs on by itself in real time.
constexpr int kFirstSyncWaitMs = 20000;
constexpr int kSyncWaitMs = 1000;
/// Simulated time without a TimeSync after which the motors are cut (the link watchdog).
constexpr uint32_t kLinkLossMs = 50;

/// What the wire link did, for its status line at exit.
struct WireCounters {
  uint32_t timeSyncs;
  uint32_t outOfStepSyncs;  ///< TimeSyncs for another time than the one due (stale, duplicated)
  uint32_t linkLosses;
  uint32_t framesSent;
  uint32_t framesReceived;
};

/// Runs the board's link over `transport` from now on: waits for the rig's TimeSync for
/// time 0, then, at every millisecond boundary, sends the firmware's frames and waits for the
/// next step. Called by initialize() for --link.
void runOverTransport(std::unique_ptr<Transport> transport);
WireCounters wireCounters();

}  // namespace link
}  // namespace board
