// hil/python/rig_session.cpp — RigSession: the world side of one HIL run for the python-can rig
// (hil/pipenav-hil): the world model, the same WorldLink, relay-node firmware instances and
// control metrics as the SIL runner, stepped one millisecond at a time by the harness, which owns
// the wire.
// SPDX-License-Identifier: Apache-2.0
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hil/sil/control_metrics.hpp"
#include "hil/sil/mission_report.hpp"
#include "hil/sil/relay_nodes.hpp"
#include "hil/sil/report.hpp"
#include "hil/sil/world_link.hpp"
#include "hil/sim/scenario.hpp"
#include "hil/sim/world.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hil::python {
namespace {

namespace sim = hil::sim;
namespace protocol = hil::protocol;

py::bytes dataOf(const protocol::Frame& frame) {
  return py::bytes(reinterpret_cast<const char*>(frame.data), frame.dlc);
}

// One run: built from a scenario, seed and length as pipenav-sil builds its run (sil_main.cpp).
class RigSession {
 public:
  RigSession(const sim::Scenario& scenario, std::optional<uint64_t> seed,
             std::optional<double> seconds)
      : scenario_(scenario),
        seed_(seed.value_or(scenario.seed)),
        world_(scenario_, seed_),
        link_(world_),
        relays_(world_) {
    stepsPerTick_ =
        std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(0.001 / world_.stepS())));
    const std::optional<double> scenarioSeconds =
        scenario_.control ? scenario_.control->durationS : std::nullopt;
    limitMs_ = static_cast<uint32_t>(
        std::lround(seconds.value_or(scenarioSeconds.value_or(10.0)) * 1000.0));
    if (scenario_.control) {
      link_.setControlSchedule(scenario_.control->commands);
      if (const auto window = sil::metricWindow(*scenario_.control, limitMs_ / 1000.0)) {
        metrics_.emplace(*window);
      }
    }
  }

  uint32_t limitMs() const { return limitMs_; }

  /// The rig's frames for the step starting at `nowMs` (commands due, sensors, radio), as
  /// (can_id, data) pairs; the harness adds the TimeSync.
  py::list frames(uint32_t nowMs) {
    out_.clear();
    link_.sensorFrames(nowMs, out_);
    // The evaluated command's interval ends with the next command, whenever it goes.
    sil::endEvaluatedInterval(metrics_ ? &*metrics_ : nullptr,
                              scenario_.control ? &*scenario_.control : nullptr,
                              link_.controlCommandSentMs());
    py::list result;
    for (const protocol::Frame& f : out_) {
      result.append(py::make_tuple(f.id, dataOf(f)));
    }
    return result;
  }

  /// One frame from the firmware, received in the step at `nowMs`.
  void accept(uint16_t canId, py::bytes data, uint32_t nowMs) {
    const std::string bytes = data;
    protocol::Frame frame;
    frame.id = canId;
    frame.dlc = static_cast<uint8_t>(bytes.size() > 8 ? 9 : bytes.size());
    for (uint8_t i = 0; i < 8; ++i) {
      frame.data[i] = i < bytes.size() ? static_cast<uint8_t>(bytes[i]) : 0;
    }
    link_.accept(frame, nowMs);
  }

  bool isAcknowledged(uint32_t nowMs) const { return link_.isAcknowledged(nowMs); }

  /// Ends the step at `tickMs`: the world's step to tickMs + 1, the relay
  /// nodes' firmware through that millisecond, the metrics;
  /// returns the stop reason ("" to go on), with the SIL's rules.
  std::string advance(uint32_t tickMs) {
    for (uint32_t i = 0; i < stepsPerTick_; ++i) {
      world_.step();
    }
    const uint32_t nextMs = tickMs + 1;
    relays_.step(nextMs);
    const sim::GroundTruth truth = world_.groundTruth();
    if (metrics_) {
      metrics_->sample(nextMs / 1000.0, truth.speedMps, truth.phiRad * 180.0 / M_PI,
                       truth.psiRad * 180.0 / M_PI);
    }
    if (nextMs >= limitMs_) {
      stopReason_ = "time limit";
    } else if (truth.jammed) {
      stopReason_ = "robot jammed";
    } else if (truth.atRouteEnd) {
      stopReason_ = "route end";
    }
    return stopReason_;
  }

  py::dict counters() const {
    const sil::WorldLinkCounters& c = link_.counters();
    return py::dict("frames_to_firmware"_a = c.framesToFirmware,
                    "frames_from_firmware"_a = c.framesFromFirmware, "tick_acks"_a = c.tickAcks,
                    "rig_protocol_errors"_a = link_.errors().total(),
                    "firmware_protocol_errors"_a = c.firmwareProtocolErrors,
                    "radio_packets_to_firmware"_a = c.radioPacketsToFirmware,
                    "radio_packets_from_firmware"_a = c.radioPacketsFromFirmware,
                    "control_commands_sent"_a = c.controlCommandsToFirmware);
  }

  std::vector<double> motorDuties() const {
    return {link_.motorDuties()[0], link_.motorDuties()[1], link_.motorDuties()[2]};
  }
  bool jammed() const { return world_.groundTruth().jammed; }
  /// The SIL runner's verdict on the fittings entered (hil/sil/report.hpp).
  std::vector<std::string> fittingFailures() const {
    return hil::sil::fittingFailures(world_.groundTruth());
  }
  /// (time_s, route_distance_m, speed_mps, psi_deg, phi_deg) now, for the plots.
  py::tuple truthSample() const {
    const sim::GroundTruth truth = world_.groundTruth();
    return py::make_tuple(world_.timeS(), truth.position.routeDistanceM, truth.speedMps,
                          truth.psiRad * 180.0 / M_PI, truth.phiRad * 180.0 / M_PI);
  }
  double timeS() const { return world_.timeS(); }
  std::string stopReason() const { return stopReason_; }
  const std::string& scenarioName() const { return scenario_.name; }
  uint64_t seed() const { return seed_; }

  /// The "ground_truth" and "control" sections of the SIL report (sil_main.cpp's report(), the
  /// same keys and meanings), as one JSON object text: {"ground_truth": ..., "control": ...}.
  /// The relay nodes' firmware that stopped (their RNAs).
  std::vector<uint16_t> failedRelayNodes() const { return relays_.failedNodes(); }

  std::string sections() const {
    const sim::GroundTruth truth = world_.groundTruth();
    const sim::ControlSpec* control = scenario_.control ? &*scenario_.control : nullptr;
    return "{\"ground_truth\": " + sil::groundTruthJson(truth) + ", \"control\": " +
           sil::controlJson(control, link_.controlCommandSentMs(), metrics_ ? &*metrics_ : nullptr,
                            truth) +
           ", \"relay_nodes\": " + sil::relayNodesJson(relays_) + ", \"mission\": " +
           sil::missionJson(sil::matchStops(sil::plannedStops(world_.network()), truth.stops),
                            truth) +
           "}";
  }

 private:
  sim::Scenario scenario_;
  uint64_t seed_;
  sim::World world_;
  sil::WorldLink link_;
  sil::RelayNodes relays_;
  std::optional<sil::ControlMetrics> metrics_;
  uint32_t stepsPerTick_ = 1;
  uint32_t limitMs_ = 0;
  std::string stopReason_;
  std::vector<protocol::Frame> out_;
};

}  // namespace

void bindRigSession(py::module_& m) {
  py::class_<RigSession>(
      m, "RigSession",
      "The world side of one HIL run (the SIL runner's world, link, relay "
      "nodes' firmware and metrics), stepped by the harness one millisecond at a "
      "time.")
      .def(py::init<const sim::Scenario&, std::optional<uint64_t>, std::optional<double>>(),
           "scenario"_a, "seed"_a = py::none(), "seconds"_a = py::none())
      .def_property_readonly("limit_ms", &RigSession::limitMs, "run length, ms")
      .def("frames", &RigSession::frames, "now_ms"_a,
           "[(can_id, data)] the rig sends for the step starting at now_ms (no TimeSync)")
      .def("accept", &RigSession::accept, "can_id"_a, "data"_a, "now_ms"_a,
           "Takes one firmware frame received during the step at now_ms.")
      .def("is_acknowledged", &RigSession::isAcknowledged, "now_ms"_a)
      .def("advance", &RigSession::advance, "tick_ms"_a,
           "Ends the step at tick_ms (world to tick_ms + 1); returns the stop reason or ''.")
      .def("counters", &RigSession::counters)
      .def_property_readonly("motor_duties", &RigSession::motorDuties)
      .def_property_readonly("jammed", &RigSession::jammed)
      .def("failed_relay_nodes", &RigSession::failedRelayNodes,
           "RNAs of the relay nodes whose firmware stopped.")
      .def("fitting_failures", &RigSession::fittingFailures,
           "One failure text per fitting the robot entered and did not pass, as pipenav-sil's")
      .def("truth_sample", &RigSession::truthSample,
           "(time_s, route_distance_m, speed_mps, psi_deg, phi_deg) of the world now")
      .def_property_readonly("time_s", &RigSession::timeS)
      .def_property_readonly("stop_reason", &RigSession::stopReason)
      .def_property_readonly("scenario_name", &RigSession::scenarioName)
      .def_property_readonly("seed", &RigSession::seed)
      .def("sections", &RigSession::sections,
           "JSON text {\"ground_truth\": ..., \"control\": ...} with the SIL report's keys");
}

}  // namespace hil::python
