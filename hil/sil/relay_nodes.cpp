// hil/sil/relay_nodes.cpp — the relay nodes' firmware instances in the SIL (relay_nodes.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "hil/sil/relay_nodes.hpp"

#include <ucontext.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "apps/relay/app.hpp"
#include "board.hpp"  // boards/native
#include "kernel/port/host/virtual_clock.hpp"
#include "kernel/scheduler.hpp"

namespace hil::sil {
namespace {

/// The firmware's own stack, as on the target a few KiB would do; generous for host frames.
constexpr std::size_t kStackBytes = 256 * 1024;
/// What the world's delivery looks like to the chip (as hil/sil/world_link.cpp hands it over).
constexpr uint8_t kDeliveredLqi = 20;
/// A console line longer than this is kept in pieces.
constexpr std::size_t kMaxLineBytes = 512;

int8_t clampRssi(double dbm) { return static_cast<int8_t>(std::clamp(dbm, -128.0, 127.0)); }

}  // namespace

// One relay node: its board, its firmware and the coroutine the firmware runs on. The firmware
// gives control back at every millisecond boundary of its virtual time (its board's rig clock),
// so resume() runs exactly one millisecond of it.
class RelayNodes::Node {
 public:
  // Leaves its own board active.
  explicit Node(uint16_t rna) : rna_(rna), stack_(kStackBytes) {
    board_.activate();
    app_ = std::make_unique<relay::App>();
    board::setRigClock(&Node::yieldToRig, this);
    board::setConsoleOutput(&Node::keepConsole, this);
    getcontext(&firmware_);
    firmware_.uc_stack.ss_sp = stack_.data();
    firmware_.uc_stack.ss_size = stack_.size();
    firmware_.uc_link = &rig_;  // if the firmware ever returns, back to the rig for good
    const uintptr_t self = reinterpret_cast<uintptr_t>(this);
    makecontext(&firmware_, reinterpret_cast<void (*)()>(&Node::entry), 2,
                static_cast<uint32_t>(self >> 32), static_cast<uint32_t>(self & 0xFFFFFFFFU));
  }

  uint16_t rna() const { return rna_; }
  board::Instance& board() { return board_; }
  bool hasEnded() const { return hasEnded_; }
  const std::vector<std::string>& lines() const { return lines_; }
  RelayNodeCounters& counters() { return counters_; }

  // With this node's board active: one millisecond of its firmware.
  void resume() {
    if (!hasEnded_) {
      swapcontext(&rig_, &firmware_);
    }
  }

 private:
  static void entry(uint32_t high, uint32_t low) {
    Node* node = reinterpret_cast<Node*>((static_cast<uintptr_t>(high) << 32) | low);
    node->app_->run();
    node->hasEnded_ = true;  // the scheduler only returns when its clock is told to stop
  }

  static void yieldToRig(void* self) {
    Node* node = static_cast<Node*>(self);
    swapcontext(&node->firmware_, &node->rig_);
  }

  static void keepConsole(void* self, const char* data, uint8_t length) {
    Node* node = static_cast<Node*>(self);
    for (uint8_t i = 0; i < length; ++i) {
      const char c = data[i];
      if (c == '\n' || node->partial_.size() >= kMaxLineBytes) {
        if (!node->partial_.empty() && node->partial_.back() == '\r') {
          node->partial_.pop_back();
        }
        node->lines_.push_back(node->partial_);
        node->partial_.clear();
        if (c == '\n') {
          continue;
        }
      }
      node->partial_ += c;
    }
  }

  uint16_t rna_;
  board::Instance board_;
  std::unique_ptr<relay::App> app_;
  std::vector<char> stack_;
  ucontext_t rig_{};
  ucontext_t firmware_{};
  bool hasEnded_ = false;
  std::vector<std::string> lines_;
  std::string partial_;
  RelayNodeCounters counters_;
};

RelayNodes::RelayNodes(sim::World& world) : world_(world) {
  board::Instance& robotBoard = board::Instance::active();
  for (const sim::Fitting& fitting : world.network().fittings()) {
    if (fitting.relay) {
      nodes_.push_back(std::make_unique<Node>(fitting.relay->rna));
      nodes_.back()->counters().rna = fitting.relay->rna;
      robotBoard.activate();
    }
  }
}

RelayNodes::~RelayNodes() = default;

void RelayNodes::step(uint32_t /*nowMs*/) {
  board::Instance& previous = board::Instance::active();
  for (const std::unique_ptr<Node>& node : nodes_) {
    node->board().activate();
    RelayNodeCounters& counters = node->counters();
    const sim::RadioEndpoint endpoints[2] = {sim::World::advertiser(node->rna()),
                                             sim::World::exchanger(node->rna())};
    for (uint8_t slot = 0; slot < 2; ++slot) {
      for (const sim::ReceivedPacket& packet : world_.takePackets(endpoints[slot])) {
        if (packet.bytes.empty()) {
          continue;
        }
        // The world carries the length byte; the chip's packet engine adds its own.
        const std::vector<uint8_t> payload(packet.bytes.begin() + 1, packet.bytes.end());
        const host::InjectResult result = board::radioChip(slot).injectPacket(
            payload, clampRssi(packet.rssiDbm), kDeliveredLqi, packet.crcOk);
        if (result == host::InjectResult::Accepted) {
          ++counters.packetsIntoRxFifo;
        } else {
          ++counters.packetsRefusedByChip;
        }
      }
    }
    node->resume();
    for (uint8_t slot = 0; slot < 2; ++slot) {
      for (const std::vector<uint8_t>& payload : board::radioChip(slot).takeTransmitted()) {
        std::vector<uint8_t> onAir;
        onAir.reserve(payload.size() + 1);
        onAir.push_back(static_cast<uint8_t>(payload.size()));
        onAir.insert(onAir.end(), payload.begin(), payload.end());
        if (world_.transmit(endpoints[slot], onAir) == sim::TransmitStatus::Queued) {
          ++counters.packetsSent;
        } else {
          ++counters.packetsRefusedByWorld;
        }
      }
    }
    const kernel::SchedulerCore* scheduler = kernel::SchedulerCore::active();
    counters.firmwareTicks = scheduler != nullptr ? scheduler->kernelStats().ticks : 0;
  }
  previous.activate();
}

std::size_t RelayNodes::size() const { return nodes_.size(); }

RelayNodeCounters RelayNodes::counters(std::size_t node) const { return nodes_[node]->counters(); }

const std::vector<std::string>& RelayNodes::consoleLines(std::size_t node) const {
  return nodes_[node]->lines();
}

std::vector<uint16_t> RelayNodes::failedNodes() const {
  std::vector<uint16_t> failed;
  board::Instance& previous = board::Instance::active();
  for (const std::unique_ptr<Node>& node : nodes_) {
    node->board().activate();
    if (node->hasEnded() || kernel::port::host::hasWatchdogExpired()) {
      failed.push_back(node->rna());
    }
  }
  previous.activate();
  return failed;
}

}  // namespace hil::sil
