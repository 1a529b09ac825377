// apps/robot/navigator.hpp — the robot's mission as a state machine over the seed paper's five
// operation parts (V.B): straight motion without radio, a relay node heard and identified from
// its RNA (Algorithm 1), stop stabilised at its stop point, sampling and upload, the node's
// motion command, the turn, the node out of service, the next leg; with a defined reaction to
// an unknown RNA, an RNA out of order, a node that never appears, and a lost or refused command.
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/robot/control/motion_command.hpp"
#include "apps/robot/control/motion_controller.hpp"
#include "apps/robot/mission_map.hpp"
#include "apps/robot/motion_command_frame.hpp"
#include "apps/robot/stop_estimator.hpp"

namespace robot {

/// A motion command from a relay node, already decoded and authenticated by the session.
struct RelayCommand {
  uint16_t rna;            ///< the node it came from
  ConfigurationType kind;  ///< the way through the fitting (a tee: teeRun or teeBranch)
  int16_t turnAzimuthDeg;  ///< the turn's direction about the pipe axis, -180..180 (0 = up)
  uint16_t turnSpeedMmps;  ///< the turn's own speed (0: the controller's default)
};

/// An advertisement (AAT) heard in this period.
struct AdvertHeard {
  uint16_t rna;
  int16_t rssiDbm;
};

/// Everything the navigator reads in one period (the app's facts, in SI units).
struct NavigatorInputs {
  static constexpr uint8_t kMaxAdverts = 4;
  float odometryM;  ///< route distance from the encoders since boot (mean wheel), m
  MotionPhase controllerPhase;
  bool isStill;       ///< at rest (|speed| < ~1 cm/s) and stabilised, in HoldStill
  bool turnComplete;  ///< ControlOutputs::turnComplete
  ControlFault controllerFault;
  bool rangeValid;  ///< a forward rangefinder reading this period
  float rangeM;
  bool rangeTooClose;   ///< the rangefinder sees a target nearer than its floor (no distance)
  uint8_t advertCount;  ///< adverts heard this period (further ones are dropped)
  AdvertHeard adverts[kMaxAdverts];
  bool commandReceived;  ///< an authenticated RelayCommand arrived
  RelayCommand command;
  bool commandRefused;           ///< the session refused a command (forged, altered, replayed)
  bool samplesReady;             ///< the sampler has its records (Sampler::isDone)
  bool uploadFinished;           ///< every record sent was acknowledged or given up
  uint8_t recordsUndeliverable;  ///< of those, the ones given up (kept and reported)
};

/// Navigator states (reportable as numbers; docs/navigator.md has the diagram).
enum class NavState : uint8_t {
  Idle = 0,          ///< not started: motors off
  Cruise = 1,        ///< part 1: straight, no radio, at cruise speed
  Approach = 2,      ///< part 2: near the stop point (or the node heard): slow
  PassUnder = 3,     ///< a passable node: on past the antenna to find the RSS peak
  Position = 4,      ///< moving to the estimated stop point (either way)
  Settle = 5,        ///< HoldStill until still and stabilised
  Sample = 6,        ///< part 3: the sampler runs
  Upload = 7,        ///< part 3: records to the node
  AwaitCommand = 8,  ///< part 4: Done-Transmission sent, waiting for the command
  Turn = 9,          ///< part 5: the turn through the fitting
  Depart = 10,       ///< leaving the node (it takes itself out of service)
  Done = 11,         ///< the last node's samples uploaded: HoldStill
  Failed = 12,       ///< the safe reaction: HoldStill and beacon the position
};

enum class NavEvent : uint8_t {
  None = 0,
  RnaHeard,       ///< the node ahead identified from its RNA (rna)
  UnknownRna,     ///< an RNA not on the map (ignored)
  RnaOutOfOrder,  ///< an RNA ahead of the expected one
  NodeSkipped,    ///< a straight-through node passed without its stop (rna)
  NodeMissing,    ///< the node ahead never appeared within leg + margin (rna)
  Stopped,        ///< at rest at the stop point (value = estimated error, m)
  UploadStarted,
  UploadIncomplete,  ///< records given up by the session (value = count)
  DoneSent,          ///< Done-Transmission (re)sent
  CommandAccepted,
  CommandRefused,
  CommandTimeout,  ///< no command within the timeout: DT sent again
  CommandLost,     ///< retries used up
  TurnStarted,
  TurnComplete,
  LegStarted,  ///< towards the next node (rna)
  MissionComplete,
  ControllerFault,
  Beacon,  ///< a position beacon is due (Failed)
};

/// Why the navigator failed (Failed state).
enum class NavFailure : uint8_t {
  None = 0,
  NodeMissing,      ///< a turning node never appeared
  OutOfOrder,       ///< a node ahead heard with a turning node between
  CommandLost,      ///< no usable command after the retries at a turning node
  ControllerFault,  ///< the motion controller stopped itself (turn timeout, IMU lost)
  StopNotReached,   ///< the stop point was not reached within the repositioning bound
};

struct NavigatorConfig {
  bool naiveStop = false;  ///< stop on the first RNA heard (the paper's; comparison)
  /// A forward rangefinder is fitted: at a node with a mapped sight the robot creeps on past
  /// dead reckoning's stop point until the wall ahead gives its fix (up to the missing margin).
  bool rangefinderFitted = false;
  /// Learn odometry's scale (slip, wheel wear) from each leg between two fixed stops, within
  /// 1 +- maxScaleError.
  bool learnOdometryScale = true;
  float maxScaleError = 0.1f;
  float cruiseSpeedMps = 0.5f;     ///< part 1 (the paper's long mission: 50 cm/s)
  float approachSpeedMps = 0.1f;   ///< near the stop point and beneath a node
  float approachDistanceM = 2.5f;  ///< slow down this far before the predicted stop point ...
  float approachFraction = 0.03f;  ///< ... plus this share of the leg (odometry's uncertainty)
  /// Beneath a passable node: slow, so that its RSS profile has many samples (the fix's noise
  /// falls with their square root; docs/navigator.md).
  float passSpeedMps = 0.03f;
  float creepSpeedMps = 0.02f;   ///< the slowest positioning speed
  float brakeMps2 = 0.1f;        ///< positioning speed profile v = sqrt(2 a d)
  float stopToleranceM = 0.01f;  ///< HoldStill when this close (plus the ramp's stopping run)
  float rampMps2 = 0.2f;         ///< the controller's set-point ramp (speedRampMps2)
  float restToleranceM = 0.02f;  ///< at rest further than this: position again
  uint8_t maxRepositions = 3;
  uint32_t positionTimeoutMs = 60000;  ///< one positioning move at most this long
  float missingMarginM = 1.0f;         ///< the node must be heard by predicted + this ...
  float missingFraction = 0.05f;       ///< ... + this share of the leg + the RSS peak's offset
  uint32_t settleTimeoutMs = 10000;    ///< HoldStill without isStill for this long: go on anyway
  uint32_t commandTimeoutMs = 5000;    ///< per Done-Transmission
  uint8_t maxCommandRetries = 5;       ///< DTs after the first (0.3^6 = 0.07 % all lost at 30 %)
  uint32_t uploadTimeoutMs = 60000;    ///< the session must finish the upload within this
  uint32_t departQuietMs = 3000;       ///< the node silent this long: out of service
  float departDistanceM = 2.0f;        ///< ... or this far from its stop point
  uint32_t beaconPeriodMs = 10000;     ///< Failed: a position beacon this often
};

/// What the app does after a step.
struct NavigatorOutputs {
  MotionCommand command;      ///< to put in force (the controller's input)
  bool commandIsNew;          ///< call MotionController::commandIsNew() (and setTurnGeometry)
  TurnGeometry geometry;      ///< with a Turn command: setTurnGeometry(contact, radius)
  bool startSampling;         ///< Sampler::start() now
  bool sendRecords;           ///< hand the sampler's records to the session for `rna`
  bool sendDoneTransmission;  ///< send Done-Transmission to `rna`
  bool beaconPosition;        ///< send a position beacon: last node `lastRna`, odometry since it
  uint16_t rna;               ///< the node in question (the one ahead or at)
  uint16_t lastRna;           ///< the last node stopped at (0: none)
  float sinceLastNodeM;       ///< odometry since that node's stop point, m
  NavState state;
  NavEvent event;    ///< at most one per step (the most important)
  float eventValue;  ///< Stopped: estimated stop error, m; UploadIncomplete: count
};

/// Counters for the report and the status line.
struct NavigatorCounters {
  uint16_t unknownRnas;
  uint16_t staleRnas;
  uint8_t nodesVisited;
  uint8_t nodesSkipped;
  uint8_t commandsRefused;
  uint8_t commandTimeouts;
  uint8_t turnsCompleted;
  uint8_t recordsUndeliverable;
};

/// The navigator. Pure logic: the app calls step() once per navigation period (e.g. 20..50 ms)
/// with the facts of that period and applies the outputs.
class Navigator {
 public:
  explicit Navigator(const NavigatorConfig& config = NavigatorConfig(),
                     const StopEstimatorConfig& estimator = StopEstimatorConfig());

  /// Puts `map` in force for the next start() (copied; it must have passed checkMap).
  void setMap(const MissionMap& map) { map_ = map; }
  /// Whether a forward rangefinder is fitted (NavigatorConfig::rangefinderFitted): the app sets it
  /// from the board before start().
  void setRangefinderFitted(bool isFitted) { config_.rangefinderFitted = isFitted; }
  /// Starts the mission at `odometryM` (the robot at its start point, facing the first leg).
  void start(float odometryM, uint32_t nowMs);
  /// Ends the mission: Idle, motors off.
  void abort();

  NavigatorOutputs step(const NavigatorInputs& in, uint32_t nowMs);

  NavState state() const { return state_; }
  NavFailure failure() const { return failure_; }
  /// Odometry metres per mapped metre, as learnt.
  float odometryScale() const { return odometryScale_; }
  /// Index into the map of the node ahead (or at).
  uint8_t nodeIndex() const { return index_; }
  const MissionMap& map() const { return map_; }
  const StopEstimator& estimator() const { return estimator_; }
  const NavigatorCounters& counters() const { return counters_; }
  const NavigatorConfig& config() const { return config_; }

 private:
  void enter(NavState state, uint32_t nowMs);
  void fail(NavFailure failure, uint32_t nowMs, NavigatorOutputs& out);
  void beginLeg(float originM, uint32_t nowMs);
  void track(float speedMps, NavigatorOutputs& out);
  void hold(NavigatorOutputs& out);
  void handleAdverts(const NavigatorInputs& in, uint32_t nowMs, NavigatorOutputs& out);
  bool moveToTarget(const NavigatorInputs& in, NavigatorOutputs& out);
  void arrive(const NavigatorInputs& in, uint32_t nowMs, NavigatorOutputs& out);
  void reanchorAfterHold();
  void afterNode(bool turned, uint32_t nowMs, NavigatorOutputs& out);
  float departSpeed(float odometryM) const;
  bool acceptCommand(const RelayCommand& command, NavigatorOutputs& out);
  void note(NavigatorOutputs& out, NavEvent event, float value = 0.0f);
  float missingMarginM() const;
  const MissionNode& node() const { return map_.nodes[index_]; }

  NavigatorConfig config_;
  MissionMap map_;
  StopEstimator estimator_;
  NavState state_ = NavState::Idle;
  NavFailure failure_ = NavFailure::None;
  uint8_t index_ = 0;
  bool heard_ = false;  // the node ahead's RNA heard in this leg
  uint32_t stateSinceMs_ = 0;
  float slowDepartUntilM_ = 0.0f;  // Depart: at the pass speed up to this odometry
  uint32_t lastHeardMs_ = 0;       // the node ahead's (Depart: the node left behind's) last advert
  uint32_t lastBeaconMs_ = 0;
  uint8_t commandRetries_ = 0;
  uint8_t repositions_ = 0;
  uint16_t lastUnknownRna_ = 0;
  uint16_t lastRna_ = 0;
  float stopPointM_ = 0.0f;     // odometry of the last stop point (the next leg's origin)
  float restOdometryM_ = 0.0f;  // the odometry when the robot stopped there
  float holdOdometryM_ = 0.0f;  // the odometry while it waits for the command
  bool stopWasFixed_ = false;   // that stop point came from a fix (not dead reckoning)
  bool legFromFix_ = false;     // the leg under way started at a fixed stop point
  bool searching_ = false;      // creeping on for the rangefinder's fix
  bool searchGivenUp_ = false;
  float odometryScale_ = 1.0f;  // odometry metres per mapped metre
  float lastOdometryM_ = 0.0f;
  MotionCommand command_ = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
  TurnGeometry geometry_ = kBootTurnGeometry;
  bool doneReported_ = false;
  NavigatorCounters counters_ = {0, 0, 0, 0, 0, 0, 0, 0};
};

kernel::FlashString navStateName(NavState state);
kernel::FlashString navEventName(NavEvent event);

}  // namespace robot
