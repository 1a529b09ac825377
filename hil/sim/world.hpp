// hil/sim/world.hpp — the world facade: a robot in a pipe network with relay nodes, stepped at a
// fixed physics rate; motor duties and pump in, sensor samples and radio packets out, and the
// ground truth a verdict needs.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hil/sim/battery.hpp"
#include "hil/sim/faults.hpp"
#include "hil/sim/noise.hpp"
#include "hil/sim/pipe_network.hpp"
#include "hil/sim/plant.hpp"
#include "hil/sim/radio_channel.hpp"
#include "hil/sim/scenario.hpp"
#include "hil/sim/sensors.hpp"

namespace hil::sim {

/// How passing a fitting ended.
enum class TurnOutcome : uint8_t {
  InProgress,       ///< the robot is in the fitting
  Succeeded,        ///< left through the exit with the tilt within the success tolerance
  Jammed,           ///< the tilt reached the jam angle: the body is wedged and cannot move
  LostWallContact,  ///< a wheel away from any opening lost its wall press (N = 0)
  Misaligned,       ///< left through the exit but tilted beyond the tolerance
  BackedOut,        ///< reversed out through the entry
  TookRun,          ///< left along a tee's or wye's run where the route turns into the branch
};

const char* toString(TurnOutcome outcome);

/// One passage through a fitting.
struct TurnRecord {
  int fitting = -1;
  std::string fittingId;
  ConfigurationType configuration = ConfigurationType::End;  ///< the route's way through it
  bool alongRun = false;  ///< on the run of a tee or wye the route turns into (not steered in)
  TurnOutcome outcome = TurnOutcome::InProgress;
  double entryTimeS = 0.0;
  double endTimeS = 0.0;
  double targetRotationRad = 0.0;    ///< the fitting's turn angle (0 for a run)
  double rotationAchievedRad = 0.0;  ///< integrated body rotation about the turn axis
  double maxTiltRad = 0.0;           ///< largest tilt relative to the pipe seen inside
};

/// A stop of the robot: it moved, then stayed below 5 mm/s for 0.2 s.
struct StopEvent {
  double timeS = 0.0;
  NetworkPosition position;
};

/// What the world's radio and relay faults did (faults.hpp).
struct FaultCounters {
  uint64_t packetsSilenced = 0;    ///< relayDown: packets a down node did not send or receive
  uint64_t packetsLost = 0;        ///< radioLoss: packets taken away from a receiver
  uint64_t packetsCorrupted = 0;   ///< radioCorruption: packets delivered with flipped bits
  uint64_t advertsRewritten = 0;   ///< wrongRna: advertisements sent with the claimed RNA
  uint64_t rogueOverheard = 0;     ///< rogue faults: packets the rogue kept to send later
  uint64_t rogueSent = 0;          ///< rogue faults: packets the rogue put on the air
  uint64_t packetsDuplicated = 0;  ///< radioDuplication: second copies delivered
  uint64_t packetsDelayed = 0;     ///< radioDelay: packets held back (released or pending)
};

/// Everything true about the world now (for verdicts, plots and logs; not for the firmware).
struct GroundTruth {
  double timeS = 0.0;
  uint64_t step = 0;
  NetworkPosition position;
  Eigen::Vector3d worldPositionM = Eigen::Vector3d::Zero();
  double speedMps = 0.0;
  double accelerationMps2 = 0.0;
  double psiRad = 0.0;
  double phiRad = 0.0;
  double psiRateRadps = 0.0;
  double phiRateRadps = 0.0;
  std::array<double, kWheels> wheelSpeedRadps{};
  std::array<double, kWheels> motorCurrentA{};
  std::array<double, kWheels> tractionN{};
  std::array<double, kWheels> normalForceN{};
  std::array<bool, kWheels> slipping{};
  std::array<double, kWheels> slipDistanceM{};  ///< accumulated |slip speed| dt per wheel
  double dragN = 0.0;
  double batteryStateOfCharge = 0.0;
  double batteryVoltageV = 0.0;
  double batteryCurrentA = 0.0;
  double chargeUsedMah = 0.0;
  double energyUsedJ = 0.0;
  bool jammed = false;
  bool atRouteEnd = false;
  bool pumpOn = false;
  std::optional<int> fitting;  ///< the fitting the robot is in, if any
  std::vector<TurnRecord> turns;
  std::vector<StopEvent> stops;
  std::array<double, kWaterChannels> waterSensorV{};
  RadioStatistics radio;
  FaultCounters faults;
};

/// The world. Single-threaded; deterministic: the same scenario, seed and call sequence give
/// bit-identical results.
class World {
 public:
  /// Builds the world from a loaded scenario (copied). The robot starts at rest (or at the
  /// scenario's start speed) with the scenario's tilt.
  explicit World(const Scenario& scenario);
  /// Same with another seed for the noise (Monte-Carlo runs).
  World(const Scenario& scenario, uint64_t seed);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances one physics step (RobotParams::physicsStepS). Cost: a few hundred ns.
  void step();
  /// `count` steps.
  void run(uint64_t count);

  double timeS() const { return static_cast<double>(step_) * stepS_; }
  uint64_t stepCount() const { return step_; }
  double stepS() const { return stepS_; }

  /// H-bridge duty of motor `wheel` (0..2), -1..1 (clamped); sign is the direction. A wheel
  /// out of range or a duty that is not finite (NaN, inf) is refused: false, nothing changes.
  bool setMotorDuty(int wheel, double duty);
  /// All three, or (false) none if any is not finite.
  bool setMotorDuties(const std::array<double, kWheels>& duties);
  void setPump(bool on) { pumpOn_ = on; }

  ImuSample readImu();
  EncoderSample readEncoders() const;
  /// Battery voltage through the divider, 10-bit ADC counts.
  uint16_t readBatteryAdc();
  /// Forward rangefinder; nullopt if the scenario has none fitted.
  std::optional<RangeSample> readRangefinder();
  /// The five water-quality channels, ADC counts.
  std::array<uint16_t, kWaterChannels> readWaterQualityAdc();

  /// Puts `fifoBytes` (as written to the TX FIFO, at most 128) on the air from `from` now.
  TransmitStatus transmit(const RadioEndpoint& from, const std::vector<uint8_t>& fifoBytes);
  /// Packets `to` has received.
  std::vector<ReceivedPacket> takePackets(const RadioEndpoint& to);
  /// RSS now between the robot and relay node `rna`, dBm (ground truth of the channel).
  double rssiToRelayDbm(uint16_t rna) const;
  static RadioEndpoint robotRadio() { return {RadioRole::Robot, 0}; }
  static RadioEndpoint advertiser(uint16_t rna) { return {RadioRole::Aat, rna}; }
  static RadioEndpoint exchanger(uint16_t rna) { return {RadioRole::Det, rna}; }
  static RadioEndpoint rogue() { return {RadioRole::Rogue, 0}; }
  /// True while a relayDown fault holds relay node `rna` down.
  bool isRelayDown(uint16_t rna) const;

  /// Adds a fault (hil/sim/faults.hpp) to those of the scenario; it starts at its atS or when
  /// the robot first reaches its atRouteM, as if it had been in the file. Returns its index.
  std::size_t addFault(const FaultSpec& fault);
  /// The faults, the scenario's first.
  const std::vector<FaultSpec>& faults() const { return faults_; }
  /// True while fault `index` acts (false for an index out of range).
  bool isFaultActive(std::size_t index) const;
  /// When fault `index` began, s of simulated time; nullopt before it has begun.
  std::optional<double> faultStartS(std::size_t index) const;

  GroundTruth groundTruth() const;
  /// The robot's distance along the route from its start, m (GroundTruth's, without the copy).
  double routeDistanceM() const { return routeDistanceM_; }
  /// Wheel 1's angle about the travel axis from left toward up, rad (roll is not actuated).
  double rollRad() const { return rollRad_; }
  const std::vector<MissionEntry>& missionMap() const { return scenario_.network.missionMap(); }
  const PipeNetwork& network() const { return scenario_.network; }
  /// The leg the robot is on: the route's, or its run detour's (`isOffRoute`).
  const RouteLeg& currentLeg() const { return path()[static_cast<std::size_t>(leg_)]; }
  /// On the run of a tee or wye where the route turns into the branch (or beyond it).
  bool isOffRoute() const { return detour_ != nullptr && leg_ >= detour_->branchLeg; }
  const RobotParams& params() const { return scenario_.robot; }
  const RobotPlant& plant() const { return plant_; }
  const Battery& battery() const { return battery_; }
  const RadioChannel& channel() const { return channel_; }

 private:
  const std::vector<RouteLeg>& path() const {
    return detour_ != nullptr ? detour_->legs : scenario_.network.legs();
  }
  void updateEnvironment();
  void enterLeg(int leg, bool forward);
  void leaveLeg(bool forward);
  void updateWay();
  void updateTurn();
  void updateStops();
  void updateFaults();
  ImuSample readImuModel();
  bool isActive(FaultKind kind, int wheel = -1) const;
  /// The battery's terminal voltage less any active sag (what the motors and the ADC see).
  double busVoltageV() const;
  /// The product of the active flow surges' factors (1 without one).
  double flowFactor() const;
  /// Radio faults on `packets` received by `to` (loss, corruption), in place.
  void applyRadioFaults(const RadioEndpoint& to, std::vector<ReceivedPacket>& packets);
  /// Rogue faults: keeps what the rogue will send of a packet just put on the air.
  void overhear(const RadioEndpoint& from, const std::vector<uint8_t>& fifoBytes);
  /// Puts the rogue's due packets on the air.
  void sendRogue();

  Scenario scenario_;
  double stepS_;
  RobotPlant plant_;
  Battery battery_;
  ImuModel imu_;
  WaterSensorModel water_;
  RadioChannel channel_;
  std::unique_ptr<RadioMedium> radio_;
  NoiseSource adcNoise_;
  NoiseSource rangeNoise_;

  uint64_t step_ = 0;
  std::array<double, kWheels> duty_{};
  bool pumpOn_ = false;
  double routeDistanceM_ = 0.0;
  int leg_ = 0;  // index into path()
  // The run detour the robot is on (it went straight on where the route turns into a branch),
  // or nullptr: the route. Points into scenario_.network.
  const RunDetour* detour_ = nullptr;
  std::optional<double> steeringSinceS_;  // on a run detour: turning toward the branch since
  double steeringFromM_ = 0.0;            // and from this far into the fitting
  bool jammed_ = false;
  double rollRad_ = 0.0;
  double cosRoll_ = 0.0;
  double sinRoll_ = 0.0;
  PlantEnvironment environment_;
  Eigen::Matrix3d pipeFrame_ = Eigen::Matrix3d::Identity();
  std::array<double, kWheels> slipDistanceM_{};
  std::vector<FaultSpec> faults_;
  std::vector<std::optional<double>> faultStartS_;
  NoiseSource faultNoise_;
  NoiseSource imuFaultNoise_;
  FaultCounters faultCounters_;
  struct RoguePacket {
    double dueS;
    double rssiDbm;
    std::vector<uint8_t> bytes;
  };
  std::vector<RoguePacket> roguePending_;  // in due order
  struct DelayedPacket {
    RadioEndpoint to;
    double dueS;
    ReceivedPacket packet;
  };
  std::vector<DelayedPacket> delayed_;  // radioDelay: in the order they were held back
  double rogueRssiDbm_ = -60.0;         // of the latest packet the rogue sent
  ImuSample lastImu_{};
  bool hasLastImu_ = false;
  // The encoder counts as reported: they follow the wheels' counts step by step except while a
  // fault holds or reverses them, and never jump when one ends (a jump would be an edge storm).
  mutable std::array<int32_t, kWheels> reportedCounts_{};
  mutable std::array<int32_t, kWheels> trueCounts_{};
  mutable bool hasEncoderCounts_ = false;
  std::vector<TurnRecord> turns_;
  int activeTurn_ = -1;
  std::vector<StopEvent> stops_;
  bool moving_ = false;
  double slowSinceS_ = -1.0;
};

}  // namespace hil::sim
