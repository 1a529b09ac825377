// apps/relay/relay_node.hpp — a relay node's radio logic (seed paper V, parts 1-5): the AAT
// advertises the RNA, the DET acknowledges the robot's measurements (exactly once to the uplink),
// answers Done-Transmission with the junction's authenticated motion command, and the node leaves
// service once the robot's beacon says it has turned (docs/relay.md).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/relay/relay_config.hpp"
#include "apps/relay/uplink.hpp"
#include "apps/session/duplicate_filter.hpp"
#include "apps/session/speck_cmac.hpp"
#include "apps/session/wire.hpp"

namespace relay {

/// Mean advertisement period: 10 RSS samples a second for the robot's stop (the stand-in
/// beacon's rate); an advertisement is 18 bytes on air, 3.8 ms at 38.4 kbit/s (1.2 ms at the
/// SIL's 120 kbit/s), a 4 % (1.2 %) duty cycle.
constexpr uint32_t kAdvertisePeriodMs = 100;
/// Each period is drawn from kAdvertisePeriodMs - 8 .. + 7 ms so that two nodes in range of the
/// robot do not collide at every advertisement when their clocks run in step.
constexpr uint8_t kAdvertiseJitterMs = 16;
/// While the robot exchanges data (a packet from it within kExchangeHoldMs), advertisements
/// slow to one a second: each one can destroy an ack or command at the robot (same node, same
/// power: no capture).
constexpr uint32_t kExchangeAdvertisePeriodMs = 1000;
constexpr uint32_t kExchangeHoldMs = 3000;

enum class RelayState : uint8_t {
  Unconfigured = 0,  ///< no valid configuration: silent, the DET ignores the robot
  Advertising = 1,   ///< in service, robot not (yet) exchanging
  Exchanging = 2,    ///< the robot's data or Done arrived within kExchangeHoldMs
  CommandSent = 3,   ///< the command was sent; waiting for the robot to turn
  OutOfService = 4,  ///< after the robot turned (or by console): silent, DET only uplinks beacons
};

struct RelayCounters {
  session::DecodeCounters decode;
  uint16_t advertisements;
  uint16_t delivered;   ///< new measurements uplinked
  uint16_t duplicates;  ///< acknowledged again, not uplinked (TooOld included)
  uint16_t staleBoot;
  uint16_t acksSent;
  uint16_t commandsSent;
  uint16_t notForThisNode;  ///< robot packets to another node
  uint16_t ignored;         ///< robot packets while unconfigured or out of service
};

class RelayNode {
 public:
  /// Takes the loaded configuration (`config` nullptr when `status` is not Ok) and starts:
  /// in service when it is valid and says so. `event` is the Boot uplink line.
  void begin(const RelayConfig* config, ConfigStatus status, uint32_t nowMs, UplinkEvent& event);

  /// Console `relay save`: starts again on `config` (already written to storage) as begin()
  /// does; `event` is the config_saved line.
  void reconfigure(const RelayConfig& config, uint32_t nowMs, UplinkEvent& event);

  /// AAT task run: true with `out` (an advertisement) when one is due.
  bool pollAdvertiser(uint32_t nowMs, session::Outgoing& out);

  /// DET: one received packet (payload after the length byte, good CRC). True with `reply`
  /// (ack or command) to send from the DET; `event.kind` != None when a line goes up.
  bool onDetPacket(const uint8_t* bytes, uint8_t length, int8_t rssiDbm, uint32_t nowMs,
                   session::Outgoing& reply, UplinkEvent& event);

  /// Console: back into service or out of it (unconfigured stays so). `event` is the line.
  void setInService(bool isInService, uint32_t nowMs, UplinkEvent& event);

  RelayState state() const { return state_; }
  bool isConfigured() const { return state_ != RelayState::Unconfigured; }
  const RelayConfig& config() const { return config_; }
  ConfigStatus configStatus() const { return configStatus_; }
  const RelayCounters& counters() const { return counters_; }

 private:
  using Outgoing = session::Outgoing;
  bool isServing() const {
    return state_ == RelayState::Advertising || state_ == RelayState::Exchanging ||
           state_ == RelayState::CommandSent;
  }
  void leaveService(ServiceReason reason, uint32_t nowMs, UplinkEvent& event);
  bool onData(const session::Packet& packet, Outgoing& reply, UplinkEvent& event);
  bool onDone(const session::Packet& packet, Outgoing& reply, UplinkEvent& event);
  void onBeacon(const session::Packet& packet, uint32_t nowMs, UplinkEvent& event);

  RelayConfig config_ = {};
  session::CmacKey key_;  // config_.key expanded
  session::DuplicateFilter filter_;
  RelayCounters counters_ = {};
  uint32_t nextAdvertiseMs_ = 0;
  uint32_t lastRobotPacketMs_ = 0;
  uint32_t jitterState_ = 0;
  uint16_t advertiseSequence_ = 0;
  ConfigStatus configStatus_ = ConfigStatus::Blank;
  RelayState state_ = RelayState::Unconfigured;
  bool hasRobotPacket_ = false;
};

}  // namespace relay
