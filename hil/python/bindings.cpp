// hil/python/bindings.cpp — pipenav_hil, the Python module (pybind11) of the world model
// (hil/sim) and of the HIL frame codec (drivers/link) for the python-can rig.
// SPDX-License-Identifier: Apache-2.0
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "hil/sim/scenario.hpp"
#include "hil/sim/world.hpp"
#include "link/codec.hpp"
#include "link/frames.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hil::python {
namespace {

constexpr const char* kModuleName = "pipenav_hil";

// ---------------------------------------------------------------------------------------------
// Plain records: every bound value type lists its attributes in FIELDS, which gives it one
// __repr__, __eq__ and as_dict() for all.

py::object plainValue(py::handle value);

/// `obj` as {field: value}, nested records as dicts and sequences as lists.
py::dict asDict(py::handle obj) {
  py::dict out;
  for (py::handle name : obj.attr("FIELDS")) {
    out[name] = plainValue(obj.attr(name));
  }
  return out;
}

py::object plainValue(py::handle value) {
  if (!py::isinstance<py::type>(value) && py::hasattr(value, "FIELDS")) {
    return asDict(value);
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    py::list items;
    for (py::handle item : value) {
      items.append(plainValue(item));
    }
    return std::move(items);
  }
  return py::reinterpret_borrow<py::object>(value);
}

std::string reprOf(py::handle obj) {
  std::string text = py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>() + "(";
  bool first = true;
  for (py::handle name : obj.attr("FIELDS")) {
    text += (first ? "" : ", ") + name.cast<std::string>() + "=" +
            py::repr(obj.attr(name)).cast<std::string>();
    first = false;
  }
  return text + ")";
}

py::object equalRecords(py::handle a, py::handle b) {
  if (!py::type::handle_of(a).is(py::type::handle_of(b))) {
    return py::reinterpret_borrow<py::object>(Py_NotImplemented);
  }
  for (py::handle name : a.attr("FIELDS")) {
    if (!a.attr(name).equal(b.attr(name))) {
      return py::bool_(false);
    }
  }
  return py::bool_(true);
}

template <typename T>
void addRecordMethods(py::class_<T>& cls, const std::vector<std::string>& fields) {
  cls.attr("FIELDS") = py::tuple(py::cast(fields));
  cls.def("__repr__", [](py::handle self) { return reprOf(self); });
  cls.def("__eq__", [](py::handle self, py::handle other) { return equalRecords(self, other); });
  cls.attr("__hash__") = py::none();
  cls.def(
      "as_dict", [](py::handle self) { return asDict(self); },
      "The fields as a dict (nested records as dicts, sequences as lists).");
}

/// A read-only record type: its fields are copied out of the C++ value.
template <typename T>
class RecordBinder {
 public:
  RecordBinder(py::handle scope, const char* name, const char* doc) : cls_(scope, name, doc) {}

  template <typename Member>
  RecordBinder& field(const char* name, Member T::*member, const char* doc) {
    cls_.def_readonly(name, member, doc);
    fields_.emplace_back(name);
    return *this;
  }

  template <typename Getter>
  RecordBinder& computed(const char* name, Getter getter, const char* doc) {
    cls_.def_property_readonly(name, getter, doc);
    fields_.emplace_back(name);
    return *this;
  }

  py::class_<T>& finish() {
    addRecordMethods(cls_, fields_);
    return cls_;
  }

 private:
  py::class_<T> cls_;
  std::vector<std::string> fields_;
};

/// The bytes of a bytes-like object (bytes, bytearray, memoryview of bytes).
std::vector<uint8_t> bytesOf(const py::buffer& data, const char* what) {
  const py::buffer_info info = data.request();
  if (info.ndim != 1 || info.itemsize != 1 || (info.size > 1 && info.strides[0] != 1)) {
    throw py::type_error(std::string(what) + " must be a contiguous bytes-like object");
  }
  const auto* first = static_cast<const uint8_t*>(info.ptr);
  return std::vector<uint8_t>(first, first + info.size);
}

py::bytes toBytes(const uint8_t* data, std::size_t count) {
  return py::bytes(reinterpret_cast<const char*>(data), count);
}

/// Creates exception `name` (a subclass of `base`) in `module`.
void addExceptionType(py::module_& module, const char* name, PyObject* base, const char* doc) {
  const std::string qualified = std::string(kModuleName) + "." + name;
  py::object type = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr));
  if (!type) {
    throw py::error_already_set();
  }
  module.attr(name) = type;
}

/// Raises the module's exception `typeName` with `message` and the given attributes.
[[noreturn]] void throwPythonError(const char* typeName, const std::string& message,
                                   const py::dict& attrs) {
  py::object type = py::module_::import(kModuleName).attr(typeName);
  py::object error = type(message);
  for (auto item : attrs) {
    py::setattr(error, item.first, item.second);
  }
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

std::string hex(uint32_t value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%03X", static_cast<unsigned>(value));
  return text;
}

// ---------------------------------------------------------------------------------------------
// World model.

[[noreturn]] void raiseScenarioError(const sim::ConfigError& error) {
  throwPythonError(
      "ScenarioError", error.what(),
      py::dict("file"_a = error.file(), "line"_a = error.line(), "column"_a = error.column(),
               "field"_a = error.field(), "problem"_a = error.problem()));
}

sim::Scenario loadScenarioOrRaise(const std::string& path) {
  sim::LoadResult<sim::Scenario> loaded = sim::loadScenario(path);
  if (!loaded) {
    raiseScenarioError(loaded.error());
  }
  return std::move(loaded.value());
}

sim::Scenario loadScenarioTextOrRaise(const std::string& text, const std::string& name,
                                      const std::string& baseDirectory) {
  sim::LoadResult<sim::Scenario> loaded = sim::loadScenarioText(text, name, baseDirectory);
  if (!loaded) {
    raiseScenarioError(loaded.error());
  }
  return std::move(loaded.value());
}

std::vector<uint16_t> relayRnas(const sim::PipeNetwork& network) {
  std::vector<uint16_t> rnas;
  for (const sim::Fitting& fitting : network.fittings()) {
    if (fitting.relay) {
      rnas.push_back(fitting.relay->rna);
    }
  }
  return rnas;
}

std::tuple<double, double, double> tupleOf(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

void bindWorldEnums(py::module_& m) {
  py::enum_<sim::ConfigurationType>(m, "ConfigurationType",
                                    "What a fitting is to the robot passing it (mission map).")
      .value("Bend45", sim::ConfigurationType::Bend45)
      .value("Bend90", sim::ConfigurationType::Bend90)
      .value("Bend135", sim::ConfigurationType::Bend135)
      .value("TeeRun", sim::ConfigurationType::TeeRun)
      .value("TeeBranch", sim::ConfigurationType::TeeBranch)
      .value("WyeRun", sim::ConfigurationType::WyeRun)
      .value("WyeBranch", sim::ConfigurationType::WyeBranch)
      .value("End", sim::ConfigurationType::End);
  py::enum_<sim::TurnOutcome>(m, "TurnOutcome", "How passing a fitting ended.")
      .value("InProgress", sim::TurnOutcome::InProgress)
      .value("Succeeded", sim::TurnOutcome::Succeeded)
      .value("Jammed", sim::TurnOutcome::Jammed)
      .value("LostWallContact", sim::TurnOutcome::LostWallContact)
      .value("Misaligned", sim::TurnOutcome::Misaligned)
      .value("BackedOut", sim::TurnOutcome::BackedOut)
      .value("TookRun", sim::TurnOutcome::TookRun);
  py::enum_<sim::LegKind>(m, "LegKind", "Kind of a piece of the route.")
      .value("Segment", sim::LegKind::Segment)
      .value("Fitting", sim::LegKind::Fitting);
  py::enum_<sim::RadioRole>(m, "RadioRole", "The robot's transceiver or a relay node's AAT/DET.")
      .value("Robot", sim::RadioRole::Robot)
      .value("Aat", sim::RadioRole::Aat)
      .value("Det", sim::RadioRole::Det)
      .value("Rogue", sim::RadioRole::Rogue);
  py::enum_<sim::TransmitStatus>(m, "TransmitStatus", "What World.transmit() did with a packet.")
      .value("Queued", sim::TransmitStatus::Queued)
      .value("Empty", sim::TransmitStatus::Empty)
      .value("TooLong", sim::TransmitStatus::TooLong)
      .value("UnknownEndpoint", sim::TransmitStatus::UnknownEndpoint)
      .value("Busy", sim::TransmitStatus::Busy)
      .value("Silenced", sim::TransmitStatus::Silenced);
  py::enum_<sim::FaultKind>(m, "FaultKind", "A fault the world injects (hil/sim/faults.hpp).")
      .value("ImuStuck", sim::FaultKind::ImuStuck)
      .value("ImuBias", sim::FaultKind::ImuBias)
      .value("EncoderStuck", sim::FaultKind::EncoderStuck)
      .value("EncoderReversed", sim::FaultKind::EncoderReversed)
      .value("BatterySag", sim::FaultKind::BatterySag)
      .value("RadioLoss", sim::FaultKind::RadioLoss)
      .value("RadioCorruption", sim::FaultKind::RadioCorruption)
      .value("RelayDown", sim::FaultKind::RelayDown)
      .value("WrongRna", sim::FaultKind::WrongRna)
      .value("RogueReplay", sim::FaultKind::RogueReplay)
      .value("RogueForge", sim::FaultKind::RogueForge)
      .value("FlowSurge", sim::FaultKind::FlowSurge)
      .value("MotorStalled", sim::FaultKind::MotorStalled)
      .value("MotorWeak", sim::FaultKind::MotorWeak)
      .value("WaterSensorOpen", sim::FaultKind::WaterSensorOpen)
      .value("WaterSensorShort", sim::FaultKind::WaterSensorShort)
      .value("ImuNoisy", sim::FaultKind::ImuNoisy)
      .value("RadioDuplication", sim::FaultKind::RadioDuplication)
      .value("RadioDelay", sim::FaultKind::RadioDelay);
}

// A fault from add_fault()'s arguments, checked as the scenario loader checks `faults:`.
sim::FaultSpec faultFromArguments(sim::FaultKind kind, std::optional<double> atS,
                                  std::optional<double> atRouteM, std::optional<double> durationS,
                                  int wheel, const std::string& axis, double value, int channel) {
  auto finiteIn = [](const char* name, double v, double lo, double hi) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      throw py::value_error(std::string(name) + " must be in [" + std::to_string(lo) + ", " +
                            std::to_string(hi) + "], not " + std::to_string(v));
    }
  };
  if (atS.has_value() == atRouteM.has_value()) {
    throw py::value_error("give at_s or at_route_m (one of them)");
  }
  sim::FaultSpec fault;
  fault.kind = kind;
  if (atS) {
    finiteIn("at_s", *atS, 0.0, 86400.0);
    fault.atS = atS;
  } else {
    finiteIn("at_route_m", *atRouteM, 0.0, 100000.0);
    fault.atRouteM = atRouteM;
  }
  if (durationS) {
    finiteIn("duration_s", *durationS, 0.001, 86400.0);
    fault.durationS = durationS;
  }
  if (wheel < 0 || wheel >= sim::kWheels) {
    throw py::index_error("wheel " + std::to_string(wheel) + " is not 0..2");
  }
  fault.wheel = wheel;
  if (axis != "x" && axis != "y" && axis != "z") {
    throw py::value_error("axis must be 'x', 'y' or 'z', not '" + axis + "'");
  }
  fault.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
  if (channel < 0 || channel >= sim::kWaterChannels) {
    throw py::index_error("channel " + std::to_string(channel) + " is not 0..4");
  }
  fault.channel = channel;
  switch (kind) {
    case sim::FaultKind::ImuBias:
      finiteIn("value (gyro bias, deg/s)", value, -250.0, 250.0);
      break;
    case sim::FaultKind::BatterySag:
      finiteIn("value (sag, V)", value, 0.0, 60.0);
      break;
    case sim::FaultKind::RadioLoss:
    case sim::FaultKind::RadioCorruption:
    case sim::FaultKind::RadioDuplication:
      finiteIn("value (probability)", value, 0.0, 1.0);
      break;
    case sim::FaultKind::FlowSurge:
      finiteIn("value (flow factor)", value, 0.0, 10.0);
      break;
    case sim::FaultKind::MotorWeak:
      finiteIn("value (torque factor)", value, 0.0, 1.0);
      break;
    case sim::FaultKind::ImuNoisy:
      // The same sigma on the gyro (deg/s) and the accelerometer (m/s^2).
      finiteIn("value (noise sigma)", value, 0.0, 20.0);
      if (value == 0.0) {
        throw py::value_error("value (noise sigma) must be above 0 for ImuNoisy");
      }
      fault.accelNoiseMps2 = value;
      break;
    case sim::FaultKind::RelayDown:
    case sim::FaultKind::WrongRna:
    case sim::FaultKind::RogueReplay:
    case sim::FaultKind::RogueForge:
    case sim::FaultKind::RadioDelay:
      throw py::value_error(std::string(sim::toString(kind)) +
                            " needs fields add_fault does not take (rna, claimsRna, delayS): "
                            "declare it in the scenario's faults: list");
    default:
      break;
  }
  fault.value = value;
  return fault;
}

void bindWorldRecords(py::module_& m) {
  RecordBinder<sim::NetworkPosition>(m, "NetworkPosition", "A place along the route.")
      .field("leg", &sim::NetworkPosition::leg, "index of the route leg")
      .field("kind", &sim::NetworkPosition::kind, "LegKind of the leg")
      .field("id", &sim::NetworkPosition::id, "segment or fitting id")
      .field("offset_m", &sim::NetworkPosition::offsetM, "distance from the leg's start, m")
      .field("route_distance_m", &sim::NetworkPosition::routeDistanceM,
             "distance from the route start, m")
      .field("off_route", &sim::NetworkPosition::offRoute,
             "along the run of a tee or wye the route turns into")
      .finish();
  RecordBinder<sim::TurnRecord>(m, "TurnRecord", "One passage through a fitting.")
      .field("fitting", &sim::TurnRecord::fitting, "fitting index in the network")
      .field("fitting_id", &sim::TurnRecord::fittingId, "fitting id in the scenario")
      .field("configuration", &sim::TurnRecord::configuration, "the route's ConfigurationType")
      .field("along_run", &sim::TurnRecord::alongRun,
             "on the run of a tee or wye the route turns into (not steered into the branch)")
      .field("outcome", &sim::TurnRecord::outcome, "TurnOutcome (InProgress while inside)")
      .field("entry_time_s", &sim::TurnRecord::entryTimeS, "entry time, s")
      .field("end_time_s", &sim::TurnRecord::endTimeS, "time the passage ended, s")
      .field("target_rotation_rad", &sim::TurnRecord::targetRotationRad,
             "the fitting's turn angle, rad (0 for a run)")
      .field("rotation_achieved_rad", &sim::TurnRecord::rotationAchievedRad,
             "integrated body rotation about the turn axis, rad")
      .field("max_tilt_rad", &sim::TurnRecord::maxTiltRad,
             "largest tilt relative to the pipe inside, rad")
      .finish();
  RecordBinder<sim::StopEvent>(m, "StopEvent",
                               "The robot moved, then stayed below 5 mm/s for 0.2 s.")
      .field("time_s", &sim::StopEvent::timeS, "time of the stop, s")
      .field("position", &sim::StopEvent::position, "NetworkPosition of the stop")
      .finish();
  RecordBinder<sim::RadioStatistics>(m, "RadioStatistics", "Counters of the channel's verdicts.")
      .field("transmitted", &sim::RadioStatistics::transmitted, "packets put on the air")
      .field("delivered", &sim::RadioStatistics::delivered, "packet receptions")
      .field("below_floor", &sim::RadioStatistics::belowFloor, "per receiver: too weak to notice")
      .field("collided", &sim::RadioStatistics::collided, "per receiver: lost to an overlap")
      .field("corrupted", &sim::RadioStatistics::corrupted, "per receiver: lost to the PER draw")
      .field("half_duplex", &sim::RadioStatistics::halfDuplex,
             "per receiver: it was transmitting itself")
      .field("rejected", &sim::RadioStatistics::rejected, "refused at transmit")
      .finish();
  RecordBinder<sim::MissionEntry>(m, "MissionEntry", "A relay node on the mission map.")
      .field("rna", &sim::MissionEntry::rna, "relay node address")
      .field("configuration", &sim::MissionEntry::configuration, "ConfigurationType there")
      .field("fitting", &sim::MissionEntry::fitting, "fitting index in the network")
      .field("route_distance_m", &sim::MissionEntry::routeDistanceM,
             "where the fitting starts along the route, m")
      .finish();
  RecordBinder<sim::ImuSample>(m, "ImuSample", "One MPU-6050 sample, raw LSB, body frame B.")
      .field("accel_lsb", &sim::ImuSample::accelLsb, "x, y, z acceleration, 16384 LSB/g")
      .field("gyro_lsb", &sim::ImuSample::gyroLsb, "x, y, z rate, 131 LSB/(deg/s)")
      .field("temperature_lsb", &sim::ImuSample::temperatureLsb,
             "die temperature raw: T = raw / 340 + 36.53 deg C")
      .finish();
  RecordBinder<sim::RangeSample>(m, "RangeSample", "Forward rangefinder reading.")
      .field("valid", &sim::RangeSample::valid, "False beyond the sensor's range")
      .field("distance_mm", &sim::RangeSample::distanceMm, "distance ahead, mm")
      .finish();
  RecordBinder<sim::ReceivedPacket>(m, "ReceivedPacket",
                                    "A packet as the receiving FIFO holds it, with its RSS.")
      .field("source", &sim::ReceivedPacket::from, "RadioEndpoint that sent it")
      .computed(
          "data",
          [](const sim::ReceivedPacket& p) { return toBytes(p.bytes.data(), p.bytes.size()); },
          "the FIFO bytes (length byte first), bytes")
      .field("rssi_dbm", &sim::ReceivedPacket::rssiDbm, "received power, dBm")
      .field("start_s", &sim::ReceivedPacket::startS, "start of its air time, s")
      .field("end_s", &sim::ReceivedPacket::endS, "end of its air time (reception), s")
      .finish();

  using Truth = sim::GroundTruth;
  RecordBinder<Truth>(m, "GroundTruth", "Everything true about the world now.")
      .field("time_s", &Truth::timeS, "simulated time, s")
      .field("step", &Truth::step, "physics steps done")
      .field("position", &Truth::position, "NetworkPosition along the route")
      .computed(
          "world_position_m", [](const Truth& t) { return tupleOf(t.worldPositionM); },
          "CoM position (x, y, z), world frame, m")
      .field("speed_mps", &Truth::speedMps, "speed along the pipe, m/s")
      .field("acceleration_mps2", &Truth::accelerationMps2, "acceleration along the pipe, m/s^2")
      .field("psi_rad", &Truth::psiRad, "tilt about y relative to the pipe, rad")
      .field("phi_rad", &Truth::phiRad, "tilt about z relative to the pipe, rad")
      .field("psi_rate_radps", &Truth::psiRateRadps, "rate of psi, rad/s")
      .field("phi_rate_radps", &Truth::phiRateRadps, "rate of phi, rad/s")
      .field("wheel_speed_radps", &Truth::wheelSpeedRadps, "wheel speeds, rad/s")
      .field("motor_current_a", &Truth::motorCurrentA, "motor currents, A")
      .field("traction_n", &Truth::tractionN, "wheel tractions on the body, N")
      .field("normal_force_n", &Truth::normalForceN, "wheel normal forces, N")
      .field("slipping", &Truth::slipping, "True for a slipping wheel")
      .field("slip_distance_m", &Truth::slipDistanceM, "accumulated slip per wheel, m")
      .field("drag_n", &Truth::dragN, "flow drag along the travel, N")
      .field("battery_state_of_charge", &Truth::batteryStateOfCharge, "0..1")
      .field("battery_voltage_v", &Truth::batteryVoltageV, "terminal voltage, V")
      .field("battery_current_a", &Truth::batteryCurrentA, "battery current, A")
      .field("charge_used_mah", &Truth::chargeUsedMah, "charge drawn, mAh")
      .field("energy_used_j", &Truth::energyUsedJ, "energy drawn, J")
      .field("jammed", &Truth::jammed, "the body is wedged in a fitting")
      .field("at_route_end", &Truth::atRouteEnd, "the robot reached the route's end")
      .field("pump_on", &Truth::pumpOn, "the micro-pump runs")
      .field("fitting", &Truth::fitting, "index of the fitting the robot is in, or None")
      .field("turns", &Truth::turns, "TurnRecord per fitting entered")
      .field("stops", &Truth::stops, "StopEvent per stop")
      .field("water_sensor_v", &Truth::waterSensorV, "water-quality sensor outputs, V")
      .field("radio", &Truth::radio, "RadioStatistics of the channel")
      .finish();
}

void bindRadioEndpoint(py::module_& m) {
  py::class_<sim::RadioEndpoint>(m, "RadioEndpoint",
                                 "The robot's transceiver, or a relay node's AAT or DET by RNA.")
      .def(py::init([](sim::RadioRole role, uint16_t rna) {
             return sim::RadioEndpoint{role, rna};
           }),
           "role"_a, "rna"_a = 0)
      .def_readonly("role", &sim::RadioEndpoint::role, "RadioRole")
      .def_readonly("rna", &sim::RadioEndpoint::rna, "relay node address; 0 for the robot")
      .def(
          "__eq__", [](const sim::RadioEndpoint& a, const sim::RadioEndpoint& b) { return a == b; },
          py::is_operator())
      .def("__hash__",
           [](const sim::RadioEndpoint& e) {
             return py::hash(py::make_tuple(static_cast<int>(e.role), e.rna));
           })
      .def("__repr__", [](const sim::RadioEndpoint& e) {
        return "RadioEndpoint(" + py::repr(py::cast(e.role)).cast<std::string>() +
               ", rna=" + std::to_string(e.rna) + ")";
      });
}

void bindScenario(py::module_& m) {
  py::class_<sim::Scenario>(m, "Scenario", "A loaded scenario (hil/scenarios/*.yaml).")
      .def_readonly("name", &sim::Scenario::name)
      .def_readonly("file", &sim::Scenario::file, "the scenario file it was loaded from")
      .def_readonly("params_file", &sim::Scenario::paramsFile, "the robot parameter file")
      .def_readonly("seed", &sim::Scenario::seed, "the scenario's noise seed")
      .def_property_readonly(
          "route_length_m", [](const sim::Scenario& s) { return s.network.routeLengthM(); },
          "length of the route, m")
      .def_property_readonly(
          "rangefinder_fitted", [](const sim::Scenario& s) { return s.start.rangefinderFitted; },
          "whether the robot carries the forward rangefinder")
      .def_property_readonly(
          "mission_map", [](const sim::Scenario& s) { return s.network.missionMap(); },
          "MissionEntry list: relay nodes along the route in order")
      .def_property_readonly(
          "relay_rnas", [](const sim::Scenario& s) { return relayRnas(s.network); },
          "RNAs of every relay node in the network, on the route or not")
      .def("__repr__", [](const sim::Scenario& s) {
        return "Scenario(name=" + py::repr(py::str(s.name)).cast<std::string>() +
               ", file=" + py::repr(py::str(s.file)).cast<std::string>() + ")";
      });

  m.def("load_scenario", &loadScenarioOrRaise, "path"_a,
        "Loads a scenario file and its robot parameters; raises ScenarioError "
        "(file, line, column, field, problem) on a bad file.");
  m.def("load_scenario_text", &loadScenarioTextOrRaise, "text"_a, "name"_a, "base_directory"_a,
        "Loads a scenario from YAML text; `name` stands for the file in errors, relative paths "
        "resolve against `base_directory`. Raises ScenarioError.");
}

void checkWheel(int wheel) {
  if (wheel < 0 || wheel >= sim::kWheels) {
    throw py::index_error("wheel " + std::to_string(wheel) + " is not 0.." +
                          std::to_string(sim::kWheels - 1));
  }
}

// A duty from Python: any finite number (the world clamps it to -1..1); NaN would poison the
// motor model for the rest of the run.
double checkedDuty(double duty, const std::string& what) {
  if (!std::isfinite(duty)) {
    throw py::value_error(what + " must be a finite number, not " + std::to_string(duty));
  }
  return duty;
}

// The seed argument: None, or an int in 0..2^63-1 (the scenario file's range).
std::optional<uint64_t> checkedSeed(const py::object& seed) {
  if (seed.is_none()) {
    return std::nullopt;
  }
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) {
    throw py::type_error("seed must be an int or None, not " + py::repr(seed).cast<std::string>());
  }
  const py::int_ value = seed.cast<py::int_>();
  if (value < py::int_(0) || value > py::int_(0x7FFFFFFFFFFFFFFFLL)) {
    throw py::value_error("seed must be in 0..2**63-1, not " + py::repr(seed).cast<std::string>());
  }
  return value.cast<uint64_t>();
}

void bindWorld(py::module_& m) {
  using sim::World;
  py::class_<World>(m, "World",
                    "The world: a robot in a pipe network with relay nodes, stepped at 1 kHz. "
                    "Deterministic: same scenario, seed and calls give identical results.")
      .def(py::init([](const sim::Scenario& scenario, const py::object& seedArgument) {
             const std::optional<uint64_t> seed = checkedSeed(seedArgument);
             return seed ? std::make_unique<World>(scenario, *seed)
                         : std::make_unique<World>(scenario);
           }),
           "scenario"_a, "seed"_a = py::none(),
           "Builds the world from `scenario` (copied); `seed` overrides the scenario's noise seed.")
      .def("step", &World::step, "Advances one physics step (step_s).")
      .def("run", &World::run, "count"_a, "Advances `count` physics steps.")
      .def_property_readonly("time_s", &World::timeS, "simulated time, s")
      .def_property_readonly("step_count", &World::stepCount, "physics steps done")
      .def_property_readonly("step_s", &World::stepS, "physics step, s")
      .def_property_readonly("roll_rad", &World::rollRad,
                             "wheel 1's angle about the travel axis from left toward up, rad")
      .def_property_readonly(
          "route_length_m", [](const World& w) { return w.network().routeLengthM(); },
          "length of the route, m")
      .def(
          "set_motor_duty",
          [](World& w, int wheel, double duty) {
            checkWheel(wheel);
            w.setMotorDuty(wheel, checkedDuty(duty, "duty"));
          },
          "wheel"_a, "duty"_a, "H-bridge duty of motor `wheel` (0..2), -1..1 (clamped).")
      .def(
          "set_motor_duties",
          [](World& w, const std::vector<double>& duties) {
            if (duties.size() != static_cast<std::size_t>(sim::kWheels)) {
              throw py::value_error("set_motor_duties takes " + std::to_string(sim::kWheels) +
                                    " duties, not " + std::to_string(duties.size()));
            }
            w.setMotorDuties({checkedDuty(duties[0], "duties[0]"),
                              checkedDuty(duties[1], "duties[1]"),
                              checkedDuty(duties[2], "duties[2]")});
          },
          "duties"_a, "H-bridge duties of the three motors, each -1..1 (clamped).")
      .def("set_pump", &World::setPump, "on"_a, "Runs or stops the micro-pump.")
      .def("read_imu", &World::readImu, "An MPU-6050 sample now (ImuSample, raw LSB).")
      .def(
          "read_encoders",
          [](const World& w) {
            const sim::EncoderSample s = w.readEncoders();
            return std::make_tuple(s.counts[0], s.counts[1], s.counts[2]);
          },
          "Cumulative signed quadrature counts of the three wheels.")
      .def("read_battery_adc", &World::readBatteryAdc,
           "Battery voltage through the divider, 10-bit ADC counts.")
      .def(
          "read_water_quality_adc",
          [](World& w) {
            const std::array<uint16_t, sim::kWaterChannels> adc = w.readWaterQualityAdc();
            return std::vector<uint16_t>(adc.begin(), adc.end());
          },
          "The five water-quality channels, 10-bit ADC counts.")
      .def("read_rangefinder", &World::readRangefinder,
           "Forward rangefinder (RangeSample), or None if the scenario fits none.")
      .def(
          "transmit",
          [](World& w, const sim::RadioEndpoint& source, const py::buffer& data) {
            return w.transmit(source, bytesOf(data, "data"));
          },
          "source"_a, "data"_a,
          "Puts the TX FIFO bytes (length byte included, at most 128) on the air from `source`.")
      .def("take_packets", &World::takePackets, "endpoint"_a,
           "The ReceivedPacket list `endpoint` has received since the last call, oldest first.")
      .def("rssi_to_relay_dbm", &World::rssiToRelayDbm, "rna"_a,
           "Channel RSS between the robot and relay node `rna` now, dBm.")
      .def_static("robot_radio", &World::robotRadio, "The robot's transceiver.")
      .def_static("advertiser", &World::advertiser, "rna"_a, "Relay node `rna`'s AAT.")
      .def_static("exchanger", &World::exchanger, "rna"_a, "Relay node `rna`'s DET.")
      .def(
          "add_fault",
          [](World& w, sim::FaultKind kind, std::optional<double> atS,
             std::optional<double> atRouteM, std::optional<double> durationS, int wheel,
             const std::string& axis, double value, int channel) {
            return w.addFault(
                faultFromArguments(kind, atS, atRouteM, durationS, wheel, axis, value, channel));
          },
          "kind"_a, "at_s"_a = py::none(), "at_route_m"_a = py::none(), "duration_s"_a = py::none(),
          "wheel"_a = 0, "axis"_a = "z", "value"_a = 0.0, "channel"_a = 0,
          "Adds a fault (FaultKind) from at_s or from when the robot reaches at_route_m, for "
          "duration_s (None: to the end); wheel for encoder and motor faults, axis and value "
          "(deg/s) for ImuBias, value in V for BatterySag, a probability for "
          "RadioLoss/RadioCorruption, the torque factor 0..1 for MotorWeak; channel (0..4) for "
          "WaterSensorOpen/WaterSensorShort; for ImuNoisy value is the extra sigma in deg/s on the "
          "gyro and in m/s^2 on the accelerometer. "
          "Returns its index. Bad values raise ValueError (IndexError for the wheel).")
      .def("is_fault_active", &World::isFaultActive, "index"_a,
           "True while fault `index` acts (the scenario's faults first).")
      .def_property_readonly(
          "fault_kinds",
          [](const World& w) {
            std::vector<sim::FaultKind> kinds;
            for (const sim::FaultSpec& f : w.faults()) {
              kinds.push_back(f.kind);
            }
            return kinds;
          },
          "The kinds of the world's faults, by index.")
      .def("ground_truth", &World::groundTruth, "Everything true about the world now.")
      .def("mission_map", &World::missionMap, "MissionEntry list along the route.");
}

// ---------------------------------------------------------------------------------------------
// Frame codec.

using protocol::Error;
using protocol::Frame;
using protocol::MessageInfo;
using protocol::MessageKind;
using protocol::SignalInfo;

const char* errorName(Error error) {
  switch (error) {
    case Error::None:
      return "NoError";
    case Error::UnknownId:
      return "UnknownId";
    case Error::WrongDirection:
      return "WrongDirection";
    case Error::WrongLength:
      return "WrongLength";
    case Error::ValueOutOfRange:
      return "ValueOutOfRange";
    case Error::VersionMismatch:
      return "VersionMismatch";
    case Error::SegmentWithoutStart:
      return "SegmentWithoutStart";
    case Error::UnexpectedPacketId:
      return "UnexpectedPacketId";
    case Error::DuplicateSegment:
      return "DuplicateSegment";
    case Error::OutOfOrderSegment:
      return "OutOfOrderSegment";
    case Error::OverlongSegment:
      return "OverlongSegment";
    case Error::OversizePacket:
      return "OversizePacket";
    case Error::SegmentTimeout:
      return "SegmentTimeout";
    case Error::PacketAborted:
      return "PacketAborted";
  }
  return "?";
}

const MessageInfo* infoOf(MessageKind kind) {
  for (const MessageInfo& info : protocol::kMessageInfo) {
    if (info.kind == kind) {
      return &info;
    }
  }
  return nullptr;
}

const MessageInfo* infoOfId(uint32_t canId) {
  for (const MessageInfo& info : protocol::kMessageInfo) {
    if (info.id == canId) {
      return &info;
    }
  }
  return nullptr;
}

template <typename T>
struct KindOf;
#define PN_PY_KIND_OF(Type, member, canId, minDlc, maxDlc, sender, comment) \
  template <>                                                               \
  struct KindOf<protocol::Type> {                                           \
    static constexpr MessageKind kKind = MessageKind::Type;                 \
  };
#define PN_PY_IGNORE(...)
PN_HIL_FRAMES(PN_PY_KIND_OF, PN_PY_IGNORE, PN_PY_IGNORE, PN_PY_IGNORE)
#undef PN_PY_KIND_OF

[[noreturn]] void raiseProtocolError(Error kind, const std::string& detail,
                                     std::optional<uint32_t> canId) {
  py::object id = canId ? py::object(py::int_(*canId)) : py::object(py::none());
  throwPythonError("ProtocolError", std::string(errorName(kind)) + ": " + detail,
                   py::dict("kind"_a = kind, "can_id"_a = id));
}

std::string messageLabel(const MessageInfo& info) { return hex(info.id) + " " + info.name; }

/// Raw value of one element of a signal in `frame` (bits beyond the DLC read as 0).
int64_t rawInFrame(const Frame& frame, const SignalInfo& signal, uint8_t element) {
  const unsigned first = signal.startBit + static_cast<unsigned>(element) * signal.bitLength;
  uint64_t raw = 0;
  for (unsigned i = 0; i < signal.bitLength; ++i) {
    const unsigned bit = first + i;
    if (bit / 8 < frame.dlc && ((frame.data[bit / 8] >> (bit % 8)) & 1u) != 0) {
      raw |= uint64_t{1} << i;
    }
  }
  if (signal.isSigned && ((raw >> (signal.bitLength - 1)) & 1u) != 0) {
    raw |= ~((uint64_t{1} << signal.bitLength) - 1u);
  }
  return static_cast<int64_t>(raw);
}

std::string elementName(const SignalInfo& signal, uint8_t element) {
  return signal.count > 1 ? std::string(signal.name) + "[" + std::to_string(element) + "]"
                          : std::string(signal.name);
}

std::string outOfRange(const MessageInfo& info, const SignalInfo& signal, uint8_t element,
                       int64_t raw) {
  return std::string(info.name) + "." + elementName(signal, element) + " = " + std::to_string(raw) +
         " outside " + std::to_string(signal.rawMin) + ".." + std::to_string(signal.rawMax);
}

/// The field of `message` (a Python message object) that is outside its range, described.
std::string findOutOfRangeField(const MessageInfo& info, py::handle message) {
  for (int16_t row = info.firstSignal; row < info.firstSignal + info.signalCount; ++row) {
    const SignalInfo& signal = protocol::kSignalInfo[row];
    const py::object value = message.attr(signal.name);
    for (uint8_t element = 0; element < signal.count; ++element) {
      const py::object item = signal.count > 1 ? py::object(value[py::int_(element)]) : value;
      const int64_t raw = item.cast<int64_t>();
      if (raw < signal.rawMin || raw > signal.rawMax) {
        return outOfRange(info, signal, element, raw);
      }
    }
  }
  return std::string(info.name) + ": a field outside its raw range";
}

/// The first field of `frame` outside its range, described; nullopt if none is.
std::optional<std::string> findOutOfRangeField(const MessageInfo& info, const Frame& frame) {
  for (int16_t row = info.firstSignal; row < info.firstSignal + info.signalCount; ++row) {
    const SignalInfo& signal = protocol::kSignalInfo[row];
    for (uint8_t element = 0; element < signal.count; ++element) {
      const int64_t raw = rawInFrame(frame, signal, element);
      if (raw < signal.rawMin || raw > signal.rawMax) {
        return outOfRange(info, signal, element, raw);
      }
    }
  }
  return std::nullopt;
}

[[noreturn]] void raiseDecodeError(Error error, const Frame& frame, const MessageInfo& info) {
  std::string detail = "frame " + messageLabel(info) + ": ";
  if (error == Error::WrongLength) {
    detail += "DLC " + std::to_string(frame.dlc) + " outside " + std::to_string(info.minDlc) +
              ".." + std::to_string(info.maxDlc);
  } else if (error == Error::ValueOutOfRange) {
    detail += findOutOfRangeField(info, frame).value_or("a field outside its raw range");
  } else {
    detail += "rejected";
  }
  raiseProtocolError(error, detail, frame.id);
}

template <typename Message>
py::tuple encodeMessage(const Message& message) {
  Frame frame = {};
  const Error error = protocol::encode(message, frame);
  if (error != Error::None) {
    const MessageInfo& info = *infoOf(KindOf<Message>::kKind);
    raiseProtocolError(error, "encode " + findOutOfRangeField(info, py::cast(message)), info.id);
  }
  return py::make_tuple(frame.id, toBytes(frame.data, frame.dlc));
}

template <typename Message>
py::object decodeAs(const Frame& frame) {
  Message message = {};
  const Error error = protocol::decode(frame, message);
  if (error != Error::None) {
    raiseDecodeError(error, frame, *infoOf(KindOf<Message>::kKind));
  }
  return py::cast(message);
}

/// A CAN frame as Python gave it: identifier, IDE flag and data bytes.
struct CanParts {
  int64_t id = 0;
  bool extended = false;
  std::vector<uint8_t> bytes;
};

/// `parts` as a Frame with `id`; a DLC above 8 is kept (saturated at 255) for a Receiver to count.
Frame frameWithId(const CanParts& parts, uint16_t id) {
  Frame frame = {};
  frame.id = id;
  frame.dlc = static_cast<uint8_t>(parts.bytes.size() > 255 ? 255 : parts.bytes.size());
  for (std::size_t i = 0; i < parts.bytes.size() && i < protocol::kMaxDataBytes; ++i) {
    frame.data[i] = parts.bytes[i];
  }
  return frame;
}

/// The frame decode() reads; raises for what no HIL frame can be.
Frame decodableFrame(const CanParts& parts) {
  if (parts.extended) {
    raiseProtocolError(Error::UnknownId,
                       "id " + hex(static_cast<uint32_t>(parts.id)) +
                           " is an extended (29-bit) identifier; the HIL frames are 11-bit",
                       std::nullopt);
  }
  if (parts.id < 0 || parts.id > protocol::kMaxStandardId) {
    raiseProtocolError(Error::UnknownId,
                       "id " + std::to_string(parts.id) + " is not an 11-bit standard identifier",
                       std::nullopt);
  }
  const uint16_t id = static_cast<uint16_t>(parts.id);
  if (parts.bytes.size() > protocol::kMaxDataBytes) {
    raiseProtocolError(Error::WrongLength,
                       "frame " + hex(id) + ": " + std::to_string(parts.bytes.size()) +
                           " data bytes, a classic CAN frame carries at most 8",
                       id);
  }
  return frameWithId(parts, id);
}

/// The frame a Receiver takes: it rejects and counts, so nothing raises here. An identifier no
/// 11-bit frame has (extended, negative, too large) becomes 0xFFFF, which it counts as UnknownId.
Frame receivedFrame(const CanParts& parts) {
  const bool standard = !parts.extended && parts.id >= 0 && parts.id <= protocol::kMaxStandardId;
  return frameWithId(parts, standard ? static_cast<uint16_t>(parts.id) : uint16_t{0xFFFF});
}

py::object decodeFrame(const CanParts& parts) {
  const Frame frame = decodableFrame(parts);
#define PN_PY_DECODE(Type, member, canId, minDlc, maxDlc, sender, comment) \
  if (frame.id == protocol::k##Type##Id) {                                 \
    return decodeAs<protocol::Type>(frame);                                \
  }
  PN_HIL_FRAMES(PN_PY_DECODE, PN_PY_IGNORE, PN_PY_IGNORE, PN_PY_IGNORE)
#undef PN_PY_DECODE
  raiseProtocolError(Error::UnknownId, "id " + hex(frame.id) + " is not in the frame table",
                     frame.id);
}

/// The parts of a python-can Message (or any object with arbitration_id, data and optionally
/// is_extended_id).
CanParts canMessageParts(py::handle message) {
  if (!py::hasattr(message, "arbitration_id") || !py::hasattr(message, "data")) {
    throw py::type_error("expected a can.Message (arbitration_id, data)");
  }
  CanParts parts;
  parts.id = message.attr("arbitration_id").cast<int64_t>();
  parts.extended =
      py::hasattr(message, "is_extended_id") && message.attr("is_extended_id").cast<bool>();
  const py::object data = message.attr("data");
  parts.bytes = bytesOf(py::buffer(data), "data");
  return parts;
}

CanParts idAndData(int64_t canId, const py::buffer& data) {
  CanParts parts;
  parts.id = canId;
  parts.bytes = bytesOf(data, "data");
  return parts;
}

py::object messageObject(const protocol::Message& message) {
  switch (message.kind) {
    case MessageKind::None:
      return py::none();
#define PN_PY_MESSAGE_CASE(Type, member, canId, minDlc, maxDlc, sender, comment) \
  case MessageKind::Type:                                                        \
    return py::cast(message.member);
      PN_HIL_FRAMES(PN_PY_MESSAGE_CASE, PN_PY_IGNORE, PN_PY_IGNORE, PN_PY_IGNORE)
#undef PN_PY_MESSAGE_CASE
  }
  return py::none();
}

template <typename Start>
py::list segmentPacket(const Start& start, const py::buffer& data) {
  const std::vector<uint8_t> bytes = bytesOf(data, "data");
  if (bytes.size() > protocol::kMaxPacketBytes) {
    raiseProtocolError(Error::OversizePacket,
                       std::to_string(bytes.size()) + " bytes, a radio packet holds at most " +
                           std::to_string(protocol::kMaxPacketBytes),
                       std::nullopt);
  }
  if (bytes.size() != start.lengthBytes) {
    throw py::value_error("start.lengthBytes is " + std::to_string(start.lengthBytes) + " but " +
                          std::to_string(bytes.size()) + " bytes were given");
  }
  protocol::PacketSegmenter segmenter;
  const Error error = segmenter.begin(start, bytes.data());
  if (error != Error::None) {
    const MessageInfo& info = *infoOf(KindOf<Start>::kKind);
    raiseProtocolError(error, "segment " + findOutOfRangeField(info, py::cast(start)), info.id);
  }
  py::list frames;
  Frame frame = {};
  while (segmenter.next(frame)) {
    frames.append(py::make_tuple(frame.id, toBytes(frame.data, frame.dlc)));
  }
  return frames;
}

/// The outcome of Receiver.accept().
struct Accepted {
  Error error = Error::None;
  py::object message = py::none();
  py::object packet = py::none();
};

Accepted acceptFrame(protocol::Receiver& receiver, const CanParts& parts, uint32_t nowMs) {
  const Frame frame = receivedFrame(parts);
  protocol::Message message = {};
  message.kind = MessageKind::None;
  Accepted accepted;
  accepted.error = receiver.accept(frame, nowMs, message);
  accepted.message = messageObject(message);
  if (message.kind == MessageKind::RadioRxStart || message.kind == MessageKind::RadioTxStart) {
    accepted.packet = toBytes(receiver.packetBytes(), receiver.packetLengthBytes());
  }
  return accepted;
}

/// Converts `value` for message field `field`: TypeError for a non-integer, ValueError for an
/// integer its C type cannot hold.
template <typename T>
T fieldValue(py::handle value, const char* message, const std::string& field) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    const std::string where = std::string(message) + "." + field;
    if (py::isinstance<py::int_>(value)) {
      throw py::value_error(where + ": " + py::repr(value).cast<std::string>() +
                            " does not fit the field's type");
    }
    throw py::type_error(where + " takes an integer, not " + py::repr(value).cast<std::string>());
  }
}

std::string signalDoc(const SignalInfo& signal) {
  std::string doc = std::string(signal.comment) + "; raw " + std::to_string(signal.rawMin) + ".." +
                    std::to_string(signal.rawMax);
  if (signal.unit[0] != '\0') {
    doc += ", physical = raw * " + std::string(signal.factor) + " " + signal.unit;
  }
  return signal.count > 1 ? doc + " (list of " + std::to_string(signal.count) + ")" : doc;
}

template <typename Message, typename T>
void addScalarField(py::class_<Message>& cls, int16_t row, T Message::*member) {
  const SignalInfo& signal = protocol::kSignalInfo[row];
  const char* messageName = infoOf(KindOf<Message>::kKind)->name;
  const std::string field = signal.name;
  cls.def_property(
      signal.name, [member](const Message& m) { return m.*member; },
      [member, messageName, field](Message& m, py::handle value) {
        m.*member = fieldValue<T>(value, messageName, field);
      },
      signalDoc(signal).c_str());
}

template <typename Message, typename T, std::size_t Count>
void addArrayField(py::class_<Message>& cls, int16_t row, T (Message::*member)[Count]) {
  const SignalInfo& signal = protocol::kSignalInfo[row];
  const char* messageName = infoOf(KindOf<Message>::kKind)->name;
  const std::string field = signal.name;
  cls.def_property(
      signal.name,
      [member](const Message& m) { return std::vector<T>(m.*member, m.*member + Count); },
      [member, messageName, field](Message& m, const py::sequence& values) {
        if (values.size() != Count) {
          throw py::value_error(std::string(messageName) + "." + field + " takes " +
                                std::to_string(Count) + " values, not " +
                                std::to_string(values.size()));
        }
        for (std::size_t i = 0; i < Count; ++i) {
          (m.*member)[i] =
              fieldValue<T>(values[i], messageName, field + "[" + std::to_string(i) + "]");
        }
      },
      signalDoc(signal).c_str());
}

py::dict signalDict(const SignalInfo& signal) {
  return py::dict("name"_a = signal.name, "start_bit"_a = signal.startBit,
                  "bit_length"_a = signal.bitLength, "count"_a = signal.count,
                  "signed"_a = signal.isSigned, "raw_min"_a = signal.rawMin,
                  "raw_max"_a = signal.rawMax, "factor"_a = py::float_(py::str(signal.factor)),
                  "unit"_a = signal.unit, "comment"_a = signal.comment);
}

/// Class attributes, constructor and record methods of a message type.
template <typename Message>
void finishMessage(py::class_<Message>& cls) {
  const MessageInfo& info = *infoOf(KindOf<Message>::kKind);
  std::vector<std::string> fields;
  py::list signals;
  for (int16_t row = info.firstSignal; row < info.firstSignal + info.signalCount; ++row) {
    fields.emplace_back(protocol::kSignalInfo[row].name);
    signals.append(signalDict(protocol::kSignalInfo[row]));
  }
  cls.def(
      py::init([](const py::args& args, const py::kwargs& kwargs) {
        Message message = {};
        py::object view = py::cast(&message, py::return_value_policy::reference);
        const py::tuple names = view.attr("FIELDS");
        const std::string typeName = infoOf(KindOf<Message>::kKind)->name;
        if (args.size() > names.size()) {
          throw py::type_error(typeName + " takes at most " + std::to_string(names.size()) +
                               " positional fields, " + std::to_string(args.size()) + " given");
        }
        for (std::size_t i = 0; i < args.size(); ++i) {
          const py::object name = names[i];
          if (kwargs.contains(name)) {
            throw py::type_error(typeName + ": field " + name.cast<std::string>() + " given twice");
          }
          view.attr(name) = args[i];
        }
        for (auto item : kwargs) {
          if (!names.contains(item.first)) {
            throw py::type_error(
                typeName + " has no field " + py::repr(item.first).cast<std::string>() +
                " (fields: " + py::str(", ").attr("join")(names).cast<std::string>() + ")");
          }
          view.attr(item.first) = item.second;
        }
        return message;
      }),
      "Fields by position (in FIELDS order) or by name; the others are 0.");
  addRecordMethods(cls, fields);
  cls.attr("NAME") = info.name;
  cls.attr("ID") = info.id;
  cls.attr("MIN_DLC") = info.minDlc;
  cls.attr("MAX_DLC") = info.maxDlc;
  cls.attr("SENDER") = info.sender;
  cls.attr("COMMENT") = info.comment;
  cls.attr("SIGNALS") = py::tuple(signals);
}

std::string messageDoc(const MessageInfo& info) {
  return std::string(info.comment) + ". CAN id " + hex(info.id) + ", DLC " +
         std::to_string(info.minDlc) +
         (info.minDlc == info.maxDlc ? "" : ".." + std::to_string(info.maxDlc)) + ", sent by " +
         (info.sender == protocol::Node::Rig ? "the rig" : "the firmware") + ".";
}

void bindProtocolEnums(py::module_& m) {
  py::enum_<protocol::Node>(m, "Node", "Which side transmits a message.")
      .value("Rig", protocol::Node::Rig)
      .value("Firmware", protocol::Node::Firmware);
  py::enum_<Error> error(m, "Error", "Why a frame was refused (NoError is C++ Error::None).");
  for (uint8_t i = 0; i < protocol::kErrorKindCount; ++i) {
    error.value(errorName(static_cast<Error>(i)), static_cast<Error>(i));
  }
}

void bindMessages(py::module_& m) {
  py::list types;
#define PN_PY_MESSAGE(Type, member, canId, minDlc, maxDlc, sender, comment) \
  {                                                                         \
    py::class_<protocol::Type> cls(m, #Type, messageDoc(*infoOf(MessageKind::Type)).c_str());
#define PN_PY_SIGNAL(Type, field, ...) \
  addScalarField(cls, protocol::detail::kRow##Type##_##field, &protocol::Type::field);
#define PN_PY_ARRAY(Type, field, ...) \
  addArrayField(cls, protocol::detail::kRow##Type##_##field, &protocol::Type::field);
#define PN_PY_END(Type) \
  finishMessage(cls);   \
  types.append(cls);    \
  }
  PN_HIL_FRAMES(PN_PY_MESSAGE, PN_PY_SIGNAL, PN_PY_ARRAY, PN_PY_END)
#undef PN_PY_MESSAGE
#undef PN_PY_SIGNAL
#undef PN_PY_ARRAY
#undef PN_PY_END
  m.attr("MESSAGE_TYPES") = py::tuple(types);
}

py::tuple encodeAny(py::handle message) {
#define PN_PY_ENCODE(Type, member, canId, minDlc, maxDlc, sender, comment) \
  if (py::isinstance<protocol::Type>(message)) {                           \
    return encodeMessage(message.cast<const protocol::Type&>());           \
  }
  PN_HIL_FRAMES(PN_PY_ENCODE, PN_PY_IGNORE, PN_PY_IGNORE, PN_PY_IGNORE)
#undef PN_PY_ENCODE
  throw py::type_error("encode() takes a pipenav_hil message (one of MESSAGE_TYPES), not " +
                       py::repr(py::type::handle_of(message)).cast<std::string>());
}

py::list segmentAny(py::handle start, const py::buffer& data) {
  if (py::isinstance<protocol::RadioRxStart>(start)) {
    return segmentPacket(start.cast<const protocol::RadioRxStart&>(), data);
  }
  if (py::isinstance<protocol::RadioTxStart>(start)) {
    return segmentPacket(start.cast<const protocol::RadioTxStart&>(), data);
  }
  throw py::type_error("segment() takes a RadioRxStart or RadioTxStart, not " +
                       py::repr(py::type::handle_of(start)).cast<std::string>());
}

void bindCodec(py::module_& m) {
  m.attr("PROTOCOL_VERSION") = protocol::kProtocolVersion;
  m.attr("MAX_DATA_BYTES") = protocol::kMaxDataBytes;
  m.attr("MAX_STANDARD_ID") = protocol::kMaxStandardId;
  m.attr("MAX_PACKET_BYTES") = protocol::kMaxPacketBytes;
  m.attr("SEGMENT_PAYLOAD_BYTES") = protocol::kSegmentPayloadBytes;
  m.attr("MAX_SEGMENTS") = protocol::kMaxSegments;
  m.attr("PACKET_ID_COUNT") = protocol::kPacketIdCount;
  m.attr("DEFAULT_SEGMENT_GAP_TIMEOUT_MS") = protocol::kDefaultSegmentGapTimeoutMs;

  bindProtocolEnums(m);
  bindMessages(m);

  m.def("encode", &encodeAny, "message"_a,
        "Encodes a message into (can_id, data bytes); raises ProtocolError (ValueOutOfRange, "
        "naming the field) if a field is outside its range.");
  m.def(
      "decode",
      [](int64_t canId, const py::buffer& data) { return decodeFrame(idAndData(canId, data)); },
      "can_id"_a, "data"_a,
      "Decodes one frame into its message object; raises ProtocolError (UnknownId, "
      "WrongLength, ValueOutOfRange) for a rejected frame.");
  m.def(
      "decode", [](py::handle canMessage) { return decodeFrame(canMessageParts(canMessage)); },
      "message"_a, "Decodes a can.Message (an extended id raises UnknownId).");
  m.def(
      "message_type",
      [](int64_t canId) -> py::object {
        const MessageInfo* info = canId >= 0 && canId <= protocol::kMaxStandardId
                                      ? infoOfId(static_cast<uint32_t>(canId))
                                      : nullptr;
        if (info == nullptr) {
          return py::none();
        }
        return py::module_::import(kModuleName).attr(info->name);
      },
      "can_id"_a, "The message class of `can_id`, or None.");
  m.def("segment_count", &protocol::segmentCount, "length_bytes"_a,
        "Segment frames a packet of `length_bytes` (0..128) needs after its start frame.");
  m.def("segment", &segmentAny, "start"_a, "data"_a,
        "Splits a radio packet into [(can_id, data)]: the start frame (RadioRxStart or "
        "RadioTxStart; its lengthBytes must equal len(data)) and its segments.");

  py::class_<protocol::ErrorCounters>(m, "ErrorCounters",
                                      "A snapshot of a Receiver's per-kind rejection counters.")
      .def("count", &protocol::ErrorCounters::count, "kind"_a,
           "Rejections of `kind` (saturates at 65535).")
      .def_property_readonly("total", &protocol::ErrorCounters::total,
                             "All rejections (saturates at 65535).")
      .def(
          "as_dict",
          [](const protocol::ErrorCounters& counters) {
            py::dict out;
            for (uint8_t i = 1; i < protocol::kErrorKindCount; ++i) {
              out[errorName(static_cast<Error>(i))] = counters.count(static_cast<Error>(i));
            }
            return out;
          },
          "{kind name: count} for every kind but NoError.")
      .def("__repr__", [](const protocol::ErrorCounters& counters) {
        std::string text = "ErrorCounters(total=" + std::to_string(counters.total());
        for (uint8_t i = 1; i < protocol::kErrorKindCount; ++i) {
          if (counters.count(static_cast<Error>(i)) != 0) {
            text += std::string(", ") + errorName(static_cast<Error>(i)) + "=" +
                    std::to_string(counters.count(static_cast<Error>(i)));
          }
        }
        return text + ")";
      });

  py::class_<Accepted>(m, "Accepted", "What Receiver.accept() made of one frame.")
      .def_readonly("error", &Accepted::error, "the Error counted for this frame, or NoError")
      .def_readonly("message", &Accepted::message,
                    "the delivered message, or None (rejected, or a packet not complete yet)")
      .def_readonly("packet", &Accepted::packet,
                    "bytes of the completed radio packet whose start is `message`, else None")
      .def("__repr__", [](const Accepted& a) {
        return std::string("Accepted(error=") + errorName(a.error) +
               ", message=" + py::repr(a.message).cast<std::string>() +
               ", packet=" + py::repr(a.packet).cast<std::string>() + ")";
      });

  py::class_<protocol::Receiver>(m, "Receiver",
                                 "Decodes the frames one side receives, reassembles radio "
                                 "packets and counts every rejection.")
      .def(py::init<protocol::Node, uint16_t>(), "local_node"_a,
           "segment_gap_timeout_ms"_a = protocol::kDefaultSegmentGapTimeoutMs,
           "`local_node` is the side it runs on: it takes only frames the other side sends.")
      .def(
          "accept",
          [](protocol::Receiver& r, int64_t canId, const py::buffer& data, uint32_t nowMs) {
            return acceptFrame(r, idAndData(canId, data), nowMs);
          },
          "can_id"_a, "data"_a, "now_ms"_a,
          "Takes one frame received at `now_ms` (caller's clock, ms); returns Accepted.")
      .def(
          "accept",
          [](protocol::Receiver& r, py::handle canMessage, uint32_t nowMs) {
            return acceptFrame(r, canMessageParts(canMessage), nowMs);
          },
          "message"_a, "now_ms"_a,
          "Takes one can.Message received at `now_ms`; an extended id counts as UnknownId.")
      .def("poll", &protocol::Receiver::poll, "now_ms"_a,
           "Drops an unfinished packet whose next segment is overdue (counts SegmentTimeout).")
      .def_property_readonly(
          "errors", [](const protocol::Receiver& r) { return r.errors(); },
          "ErrorCounters snapshot");
}

}  // namespace
}  // namespace hil::python

#undef PN_PY_IGNORE

namespace hil::python {
void bindRigSession(py::module_& m);  // rig_session.cpp
}

PYBIND11_MODULE(pipenav_hil, m) {
  using namespace hil::python;
  m.doc() =
      "pipenav HIL: the world model (hil/sim) and the CAN frame codec (drivers/link) for the "
      "python-can rig.";
  addExceptionType(m, "ScenarioError", PyExc_ValueError,
                   "A bad scenario or parameter file; attributes file, line, column (1-based, 0 "
                   "if unknown), field and problem; str() is 'file:line:column: field: problem'.");
  addExceptionType(m, "ProtocolError", PyExc_ValueError,
                   "A frame or message the codec refused; attribute kind (Error) and can_id.");
  bindWorldEnums(m);
  bindRadioEndpoint(m);
  bindWorldRecords(m);
  bindScenario(m);
  bindWorld(m);
  bindCodec(m);
  bindRigSession(m);
}
