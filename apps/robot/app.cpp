// apps/robot/app.cpp — the robot firmware's tasks, interrupt bodies and console (app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/app.hpp"

#include "apps/common/device_health.hpp"
#include "apps/robot/mission_map.hpp"
#include "apps/robot/motion_console.hpp"
#include "apps/robot/radio_adapters.hpp"
#include "apps/session/boot_counter.hpp"
#include "boards/robot_mega2560/task_budgets.hpp"  // generated from its board.json
#include "kernel/assert.hpp"
#include "kernel/port.hpp"

namespace robot {
namespace {

constexpr uint16_t kControlPeriodTicks = 5;  // 200 Hz: encoders in, control, motors out
constexpr float kControlPeriodS = kControlPeriodTicks / 1000.0f;
constexpr uint16_t kSensorPeriodTicks = 100;
/// Protects gears and bridges on a reversal (0 -> full duty in 25 ms) without slowing the
/// controller, whose own steps are far smaller.
constexpr uint16_t kMotorSlewPermillePerMs = 40;
/// The IMU probe includes the chip's 100 ms reset; at boot the image waits this long at most
/// for a verdict so that the banner can report it.
constexpr uint16_t kImuBootVerdictMs = 250;
constexpr uint16_t kNavigationPeriodTicks = 50;
/// After the turn at a node (or the pass through its run) the robot tells it so this many
/// times, this far apart: the beacons are not acknowledged (the robot is driving away).
constexpr uint8_t kTurnedBeacons = 3;
constexpr uint32_t kTurnedBeaconPeriodMs = 100;
/// The robot is "still" for the navigator below this speed, in HoldStill with the LQR on.
constexpr float kStillSpeedMps = 0.01f;

using MapStore = MissionMapStore<board::Eeprom, kMissionMapAddress>;

uint32_t nowMs() { return kernel::SchedulerCore::nowTicks(); }

// The deployment key: 16 bytes and their CRC-16 (session::crc16Ccitt). Blank, damaged, all-zero
// or all-0xFF: none, and every command is refused (docs/radio-session.md).
template <typename Storage>
bool loadDeploymentKey(Storage& storage, session::Key& key) {
  uint8_t image[sizeof key.bytes + 2];
  if (!storage.read(kDeploymentKeyAddress, image, sizeof image)) {
    return false;
  }
  const uint16_t crc = static_cast<uint16_t>(image[16] | (image[17] << 8));
  bool isZero = true;
  bool isErased = true;
  for (uint8_t i = 0; i < sizeof key.bytes; ++i) {
    isZero = isZero && image[i] == 0x00;
    isErased = isErased && image[i] == 0xFF;
    key.bytes[i] = image[i];
  }
  return !isZero && !isErased && session::crc16Ccitt(image, sizeof key.bytes) == crc;
}

// The observer checks samples against the ranges the IMU is configured with.
// The controller's defaults in flash: built in place, they were a 132-byte initializer image in
// SRAM (docs/analyze.md, "Memory").
constexpr MotionControllerConfig kControllerDefaults PN_PROGMEM{};

MotionControllerConfig controllerConfig() {
  const drivers::mpu6050::Configuration& imuConfig = drivers::mpu6050::kControlLoopConfiguration;
  MotionControllerConfig config = kernel::progmemObject(kControllerDefaults);
  config.observer.accelRangeMps2 =
      drivers::mpu6050::accelMps2PerLsb(imuConfig.accelRange) * 32768.0f;
  config.observer.gyroRangeRadPerS =
      drivers::mpu6050::gyroRadPerSPerLsb(imuConfig.gyroRange) * 32768.0f;
  return config;
}

// On the AVR an image holds exactly one App (main.cpp's `image`): its tasks, interrupt bodies
// and console callbacks reach it at its link-time address, so member accesses are absolute
// (lds/sts) instead of relative to the context pointer, which costs extra instructions for
// every member beyond the 63-byte displacement. A host process may hold several.
#if defined(__AVR__)
App& app(void*) { return image; }
#else
App& app(void* self) { return *static_cast<App*>(self); }
#endif

void appendSensor(common::TextBuffer& out, kernel::FlashString name,
                  const drivers::SensorChannel& s, uint8_t decimals) {
  out.append(' ').append(name).append('=');
  switch (s.status()) {
    case drivers::SensorStatus::NoSample:
      out.append(PN_FLASH_STRING("none"));
      break;
    case drivers::SensorStatus::Saturated:
      out.append(PN_FLASH_STRING("sat"));
      break;
    case drivers::SensorStatus::BadCalibration:
      out.append(PN_FLASH_STRING("badcal"));
      break;
    case drivers::SensorStatus::BelowRange:
    case drivers::SensorStatus::AboveRange:
      out.appendDecimal(s.rawValue(), decimals).append('!');  // out of range: flagged
      break;
    case drivers::SensorStatus::Ok:
      out.appendDecimal(s.value(), decimals);
      break;
  }
}

// The forward rangefinder on the devices line: its distance, or why there is none (not fitted,
// nothing read yet, nearer than its floor, no target, a broken output, an unusable curve).
void appendRange(common::TextBuffer& out, const drivers::AnalogRangefinder& r, bool isFitted) {
  out.append(PN_FLASH_STRING(" range_mm="));
  if (!isFitted) {
    out.append(PN_FLASH_STRING("off"));
    return;
  }
  switch (r.reading().status) {
    case drivers::RangeStatus::Valid:
      out.appendUnsigned(r.reading().distanceMm);
      break;
    case drivers::RangeStatus::NoSample:
      out.append(PN_FLASH_STRING("none"));
      break;
    case drivers::RangeStatus::TooClose:
      out.append(PN_FLASH_STRING("close"));
      break;
    case drivers::RangeStatus::NoTarget:
      out.append(PN_FLASH_STRING("far"));
      break;
    case drivers::RangeStatus::Fault:
      out.append(PN_FLASH_STRING("fault"));
      break;
    case drivers::RangeStatus::BadCurve:
      out.append(PN_FLASH_STRING("badcurve"));
      break;
  }
}

}  // namespace

// name, function, period [ticks], offset [ticks], budget [us]. The budgets are the board's
// (boards/robot_mega2560/board.json, budgets.task_wcet_us), which scripts/analyze checks the
// measured worst runs against: interrupts that land in a run count (docs/analyze.md).
const kernel::TaskSpec App::kTasks[kTaskCount] = {
    {"radio", &App::radioTask, 10, 2, board::budget::kRadioUs},
    {"imu", &App::imuTask, 2, 0, board::budget::kImuUs},
    {"control", &App::controlTask, kControlPeriodTicks, 0, board::budget::kControlUs},
    {"sensors", &App::sensorsTask, kSensorPeriodTicks, 3, board::budget::kSensorsUs},
    {"heartbeat", &App::heartbeatTask, 500, 0, board::budget::kHeartbeatUs},
    {"console", &App::consoleTask, common::ConsoleService::kPeriodTicks, 1,
     board::budget::kConsoleUs},
    {"navigation", &App::navigationTask, kNavigationPeriodTicks, 4, board::budget::kNavigationUs},
};

App::App()
    : imuSample_{{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 0.0f},
      motor1_(kMotorSlewPermillePerMs),
      motor2_(kMotorSlewPermillePerMs),
      motor3_(kMotorSlewPermillePerMs),
      // Over the kernel's cycle counter: its 32-bit differences are wrap-safe (a microsecond
      // clock derived from it would wrap at 2^28 and give a zero speed every 268 s).
      wheelSpeeds_(board::kEncoderCountsPerWheelRev,
                   static_cast<float>(kernel::port::kCyclesPerSecond)),
      controller_(controllerConfig()),
      motionCommand_{MotionPhase::Idle, 0.0f, 0.0f, 0.0f},
      turnGeometry_(kBootTurnGeometry),
      waterSensors_{drivers::SensorChannel(waterSensorCalibration(0)),
                    drivers::SensorChannel(waterSensorCalibration(1)),
                    drivers::SensorChannel(waterSensorCalibration(2)),
                    drivers::SensorChannel(waterSensorCalibration(3)),
                    drivers::SensorChannel(waterSensorCalibration(4))},
      battery_(batteryCalibration()),
      rangefinder_(board::kRangefinderCurve),
      session_(session::Key(), 0),
      scheduler_(kTasks, this),
      consoleService_(&board::consoleWrite, scheduler_, {4, &App::formatDeviceLines},
                      &board::consoleRead, &App::onConsoleLine, &board::consoleInputLost) {}

void App::run() {
  motor1_.initialize();
  motor2_.initialize();
  motor3_.initialize();
  pump_.initialize();
  if (radio_.start()) {
    board::attachRadioInterrupt(&App::onRadioInterrupt, this);
    board::enableRadioInterrupt();
  }
  board::attachImuInterrupt(&App::onImuInterrupt, this);
  board::enableImuInterrupt();
  imu_.start();
  for (uint16_t ms = 0;
       ms < kImuBootVerdictMs && imu_.health() == drivers::mpu6050::Health::Starting; ++ms) {
    imu_.update();
    kernel::port::delayUs(1000);
  }
  controller_.setTurnGeometry(turnGeometry_.contactRadiusM(), turnGeometry_.turnRadiusM());
  consoleService_.sendBanner("robot", board::kName, kernel::port::resetFlags(),
                             kernel::lastAssertId(), &App::appendDeviceHealth);
  loadConfiguration();
  scheduler_.start();
  scheduler_.run();
}

// The boot number (exactly-once and replay protection hang on it), the deployment key and the
// mission map from EEPROM. A map a deployment wrote there starts the mission at boot; the
// compiled-in one waits for `mission start` (a robot on the bench must not drive off).
void App::loadConfiguration() {
  uint16_t bootId = 0;
  session::BootCounter<Storage> bootCounter(storage_, kBootCounterAddress);
  // The new number is written in the background (the console task polls the EEPROM), long
  // before the first packet of an exchange (the first stop is minutes away).
  const session::BootCounterStatus bootStatus = bootCounter.advance(bootId);
  session::Key key;
  hasKey_ = loadDeploymentKey(storage_, key) && bootStatus != session::BootCounterStatus::Lost &&
            bootStatus != session::BootCounterStatus::StorageError;
  session_ = session::RobotSession(key, bootId);
  MapStore store;
  MissionMap map;
  ImageError error = ImageError::None;
  const MapSource source = store.load(map, error);
  navigator_.setMap(map);
  editMap_ = map;
  if (source == MapSource::Eeprom) {
    startMission();
  }
}

// ---- Interrupts -------------------------------------------------------------------------------
void App::onRadioInterrupt(void* self) {
  App& a = app(self);
  a.radio_.onInterrupt();
  a.scheduler_.signal(kRadioTask);
}

// Latched INT: a change to high is a new sample; the change back (the read cleared it) is not.
void App::onImuInterrupt(void* self) {
  if (board::ImuInt::read()) {
    App& a = app(self);
    a.imu_.notifyDataReady();
    a.scheduler_.signal(kImuTask);
  }
}

// ---- Task bodies (inlined into their one caller, the task function below) --------------------
// Every 10 ms and at once on a packet: what the radio heard goes to the session (advertisements
// and an accepted command are kept for the next navigation step), then what the session (or a
// turned beacon) has to send goes out.
__attribute__((always_inline)) inline void App::serviceRadio() {
  while (radio_.service(lastPacket_)) {
    takeRadioEvent(
        session_.onPacket(lastPacket_.payload, lastPacket_.length, lastPacket_.rssiDbm, nowMs()),
        lastPacket_.rssiDbm);
  }
  const uint32_t now = nowMs();
  if (session_.poll(now, outgoing_)) {
    transmit(outgoing_);
  } else if (turnedBeaconsLeft_ != 0 && static_cast<int32_t>(now - nextBeaconMs_) >= 0 &&
             session_.makeBeacon(session::RobotActivity::Turned, turnedRna_, 0, outgoing_)) {
    --turnedBeaconsLeft_;
    nextBeaconMs_ = now + kTurnedBeaconPeriodMs;
    transmit(outgoing_);
  }
}

void App::transmit(const session::Outgoing& out) {
  if (radio_.radio().transmit(out.bytes, out.length) != drivers::Cc1200Error::None &&
      transmitErrors_ != 0xFFFFU) {
    ++transmitErrors_;  // the session retries what matters (data, Done)
  }
}

void App::takeRadioEvent(session::SessionEvent event, int8_t rssiDbm) {
  if (event == session::SessionEvent::Advertisement &&
      advertCount_ < NavigatorInputs::kMaxAdverts) {
    adverts_[advertCount_++] = {session_.advertisedRna(), rssiDbm};
  } else if (event == session::SessionEvent::Command && exchangeRna_ != 0) {
    const MissionMap& map = navigator_.map();
    const int8_t index = map.indexOf(exchangeRna_);
    RelayCommand command;
    if (index >= 0 && relayCommandFrom(session_.command(), exchangeRna_,
                                       map.nodes[static_cast<uint8_t>(index)].type, command)) {
      pendingCommand_ = command;
      isCommandPending_ = true;
    } else if (navigatorRefused_ != 0xFFFFU) {
      ++navigatorRefused_;
    }
  }
}

// Every 2 ms, and at once on data-ready: moves the IMU's bus state machine on (a burst read takes
// ~0.5 ms on the wire, the task never waits for it) and converts a new sample.
// Nothing of this task runs in a tick with a control run: the sample's conversion (~1,900
// cycles with the interrupts that land in it) and the bus bookkeeping (~700) together with the
// control step overran the 1-ms tick (docs/kernel.md, "Tick budget"). The control step uses the
// newest converted sample; a new one (its data-ready flag is kept by the driver) waits at most
// the 2 ms to this task's next release.
__attribute__((always_inline)) inline void App::serviceImu() {
  if (scheduler_.isReleasedThisPass(kControlTask)) {
    return;
  }
  imu_.update();
  if (imu_.takeSample(imuSample_)) {
    isImuSampleFresh_ = true;
  }
}

drivers::DeviceStatus App::imuStatus() const {
  using drivers::mpu6050::Health;
  const uint8_t code = static_cast<uint8_t>(imu_.lastBusError());
  switch (imu_.health()) {
    case Health::Starting:
      return {drivers::DeviceHealth::Unknown, 0};
    case Health::Ok:
      return {drivers::DeviceHealth::Ok, 0};
    case Health::Absent:
      return {drivers::DeviceHealth::Absent, code};
    case Health::Stuck:
    case Health::BusError:
      break;
  }
  return {drivers::DeviceHealth::Fault, code};
}

// A new command's fitting geometry goes to the turn generator before its phase takes effect in
// the next step.
void App::takeNewCommand() {
  controller_.setTurnGeometry(turnGeometry_.contactRadiusM(), turnGeometry_.turnRadiusM());
  controller_.commandIsNew();
}

// A command from the board's command source (the rig on the native board); the last one stays
// in force. A command with an impossible geometry is refused and counted.
__attribute__((always_inline)) inline void App::takeMotionCommand() {
  board::ControlCommandFrame frame;
  if (!board::takeControlCommand(frame)) {
    return;
  }
  if (!takeControlCommandFrame(frame, motionCommand_, turnGeometry_)) {
    if (refusedCommands_ < 0xFFFFU) {
      ++refusedCommands_;
    }
    return;
  }
  stopMission();  // a command from the rig or the bench takes over from the navigator
  takeNewCommand();
}

void App::startMission() {
  navigator_.start(controller_.observer().distanceM(), nowMs());
  isNavigating_ = true;
  lastNavState_ = NavState::Idle;
}

void App::stopMission() {
  if (isNavigating_) {
    navigator_.abort();
    isNavigating_ = false;
  }
}

// Every 50 ms while a mission runs: the navigator's step over what the controller, the radio
// and the sampler did since the last one; its outputs go to the controller, the sampler and the
// session.
__attribute__((always_inline)) inline void App::navigate() {
  if (!isNavigating_) {
    advertCount_ = 0;
    isCommandPending_ = false;
    return;
  }
  if (isCommandPending_ && navigator_.state() != NavState::Upload &&
      navigator_.state() != NavState::AwaitCommand) {
    isCommandPending_ = false;  // a late answer for a node the navigator has left
  }
  const uint32_t now = nowMs();
  NavigatorInputs in = {};
  in.odometryM = controller_.observer().distanceM();
  in.controllerPhase = controlOutputs_.phase;
  const float speed = controller_.observer().speedMps();
  in.isStill = controlOutputs_.phase == MotionPhase::HoldStill &&
               controlOutputs_.stabiliserActive && speed < kStillSpeedMps &&
               speed > -kStillSpeedMps;
  in.turnComplete = controlOutputs_.turnComplete;
  in.controllerFault = controlOutputs_.fault;
  // The sensors task's reading, once: the distance now is shorter by what the robot drove
  // since it was converted (up to ~150 ms at 10 cm/s: 1.5 cm, more than the stop tolerance).
  // A fitted rangefinder whose output is broken counts as none: the navigator must not creep
  // on for a wall it cannot see.
  const drivers::RangeReading& range = rangefinder_.reading();
  navigator_.setRangefinderFitted(board::rangefinderFitted() &&
                                  range.status != drivers::RangeStatus::Fault &&
                                  range.status != drivers::RangeStatus::BadCurve);
  in.rangeValid = false;
  in.rangeM = 0.0f;
  in.rangeTooClose = false;
  if (isRangeFresh_) {
    isRangeFresh_ = false;
    if (range.status == drivers::RangeStatus::Valid) {
      in.rangeValid = true;
      in.rangeM = 0.001f * static_cast<float>(range.distanceMm) - (in.odometryM - rangeOdometryM_);
    }
    in.rangeTooClose = range.status == drivers::RangeStatus::TooClose;
  }
  in.advertCount = advertCount_;
  for (uint8_t i = 0; i < advertCount_; ++i) {
    in.adverts[i] = adverts_[i];
  }
  advertCount_ = 0;
  // The command can come before the navigator waits for it (the relay answers Done within a few
  // milliseconds, the navigator looks every 50): it waits here until the navigator does.
  in.commandReceived = isCommandPending_ && navigator_.state() == NavState::AwaitCommand;
  in.command = pendingCommand_;
  if (in.commandReceived) {
    isCommandPending_ = false;
  }
  const uint16_t refused =
      static_cast<uint16_t>(session_.commandCounters().refused() + navigatorRefused_);
  in.commandRefused = refused != commandsRefusedSeen_;
  commandsRefusedSeen_ = refused;
  in.samplesReady = sampler_.isDone();
  in.uploadFinished = exchangeRna_ != 0 && session_.state() != session::ExchangeState::SendingData;
  in.recordsUndeliverable = session_.undeliveredInExchange();

  const NavigatorOutputs out = navigator_.step(in, now);
  // The command is in force every step (a TrackSpeed set-point changes without a new phase);
  // only a new phase restarts the controller's phase logic.
  motionCommand_ = out.command;
  if (out.commandIsNew) {
    if (out.command.phase == MotionPhase::Turn) {
      turnGeometry_ = out.geometry;
    }
    takeNewCommand();
  }
  if (out.startSampling) {
    const SamplerConfig& c = sampler_.config();
    sampler_.start(pump_.start(c.pumpFrequencyHz, c.pumpAmplitudeVpp, c.pumpMs, now), out.rna, now);
  }
  if (out.sendRecords) {
    ++samplesTaken_;
    if (!session_.store(measurementFrom(sampler_.records(), Sampler::recordCount(), now)) &&
        recordsStoreRefused_ != 0xFFFFU) {
      ++recordsStoreRefused_;  // in the status line: never dropped silently
    }
    sampler_.reset();
    exchangeRna_ = out.rna;
    session_.beginExchange(out.rna, now);
  }
  // Done again when the navigator asks for it and no answer is on its way: the session's own
  // retries were used up, or the command that came was refused.
  if (out.sendDoneTransmission && !isCommandPending_ &&
      session_.state() != session::ExchangeState::AwaitingCommand) {
    exchangeRna_ = out.rna;
    session_.beginExchange(out.rna, now);
  }
  if (out.beaconPosition &&
      session_.makeBeacon(session::RobotActivity::Failed, out.lastRna,
                          static_cast<uint16_t>(out.sinceLastNodeM * 100.0f), outgoing_)) {
    transmit(outgoing_);
  }
  // Past the node (turned, or through its run): the exchange is over and the node is told.
  if (out.state == NavState::Depart && lastNavState_ != NavState::Depart && exchangeRna_ != 0) {
    session_.finishExchange();
    turnedRna_ = exchangeRna_;
    turnedBeaconsLeft_ = kTurnedBeacons;
    nextBeaconMs_ = now;
    exchangeRna_ = 0;
  }
  lastNavState_ = out.state;
}

// Every 5 ms: encoders and the newest IMU sample in, one control step (observer, LQR, three
// wheel PIDs, the phase logic), motors out. Idle keeps the bridges disarmed.
__attribute__((always_inline)) inline void App::control() {
  takeMotionCommand();
  // An encoder edge source masked for a storm (docs/kernel.md, "Interrupt storms"): its counts
  // are not to be trusted, so the command falls back to Idle, whose step disarms the bridges,
  // and stays there until a new command after the source is back.
  if (board::serviceEncoderGuards() && motionCommand_.phase != MotionPhase::Idle) {
    motionCommand_ = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
    controller_.commandIsNew();
  }
  const uint32_t now = kernel::port::cycles();
  const int32_t counts[3] = {board::Encoder1::count(), board::Encoder2::count(),
                             board::Encoder3::count()};

  ControlInputs in;
  wheelSpeeds_.update(counts, now, in.wheelRadPerS);
  in.command = motionCommand_;
  for (uint8_t i = 0; i < 3; ++i) {
    in.accelMps2[i] = imuSample_.accelMps2[i];
    in.gyroRadPerS[i] = imuSample_.gyroRadPerS[i];
  }
  in.imuFresh = isImuSampleFresh_;
  isImuSampleFresh_ = false;
  in.batteryV = battery_.status() == drivers::SensorStatus::Ok ? battery_.value() : 12.0f;
  in.batteryReadingV = robot::batteryReadingV(battery_);  // failsafes (docs/control.md)
  controlOutputs_ = controller_.step(in, kControlPeriodS);

  if (controlOutputs_.armBridges) {
    board::Motors::arm();
  } else {
    board::Motors::failsafe();
  }
  motor1_.setTarget(static_cast<int16_t>(controlOutputs_.duty[0] * 1000.0f));
  motor2_.setTarget(static_cast<int16_t>(controlOutputs_.duty[1] * 1000.0f));
  motor3_.setTarget(static_cast<int16_t>(controlOutputs_.duty[2] * 1000.0f));
  motor1_.update(kControlPeriodTicks);
  motor2_.update(kControlPeriodTicks);
  motor3_.update(kControlPeriodTicks);
}

__attribute__((always_inline)) inline void App::sampleSensors() {
  constexpr float kElapsedS = kSensorPeriodTicks / 1000.0f;
  for (uint8_t i = 0; i < kWaterSensorCount; ++i) {
    waterSensors_[i].update(board::Adc::result(i), board::Adc::kFullScale, kElapsedS);
  }
  battery_.update(board::Adc::result(board::kBatteryAdcIndex), board::Adc::kFullScale, kElapsedS);
  // The rangefinder's reading (10 Hz, as the sensor ranges) and the odometry it belongs to: that
  // of the sweep's start where the result is of the last sweep (its conversion came within
  // 12 ms of it), else now.
  const float odometryM = controller_.observer().distanceM();
  if (board::rangefinderFitted()) {
    rangefinder_.update(board::Adc::result(board::kRangefinderAdcIndex), board::Adc::kFullScale);
    rangeOdometryM_ = board::kAdcResultsAreOfLastSweep ? sweepOdometryM_ : odometryM;
    isRangeFresh_ = true;
  }
  sweepOdometryM_ = odometryM;
  board::Adc::startSweep();  // ready, 12 ms from now, for the next run
  pump_.update(kernel::SchedulerCore::nowTicks());
  sampler_.step(waterSensors_, kernel::SchedulerCore::nowTicks());
}

// ---- Task functions (kernel::TaskFunction) ---------------------------------------------------
void App::radioTask(void* self) { app(self).serviceRadio(); }
void App::imuTask(void* self) { app(self).serviceImu(); }
void App::controlTask(void* self) { app(self).control(); }
void App::sensorsTask(void* self) { app(self).sampleSensors(); }
void App::heartbeatTask(void*) { board::StatusLed::toggle(); }
void App::consoleTask(void* self) {
  board::Eeprom::poll();  // a `map save` in progress: one byte per run
  app(self).consoleService_.run();
}
void App::navigationTask(void* self) { app(self).navigate(); }

// ---- Status lines ----------------------------------------------------------------------------
void App::appendDeviceHealth(void* self, common::TextBuffer& out) {
  const App& a = app(self);
  common::appendDeviceStatus(out, PN_FLASH_STRING("radio"), a.radio_.status());
  common::appendDeviceStatus(out, PN_FLASH_STRING("imu"), a.imuStatus());
}

void App::formatDeviceLines(void* self, common::TextBuffer& out, uint8_t index) {
  const App& a = app(self);
  if (index == 0) {
    out.append(PN_FLASH_STRING("devices"));
    appendDeviceHealth(self, out);
    out.appendField(PN_FLASH_STRING("radio_rx"), a.radio_.packetsReceived());
    out.append(PN_FLASH_STRING(" motors="))
        .append(board::Motors::isArmed() ? PN_FLASH_STRING("armed") : PN_FLASH_STRING("disarmed"));
    out.append(PN_FLASH_STRING(" phase="))
        .appendUnsigned(static_cast<uint8_t>(a.controlOutputs_.phase));
    out.appendField(PN_FLASH_STRING("fault"), static_cast<uint8_t>(a.controlOutputs_.fault));
    out.appendField(PN_FLASH_STRING("commands_refused"), a.refusedCommands_);
    out.append(PN_FLASH_STRING(" encoder_invalid="))
        .appendUnsigned(board::Encoder1::invalidTransitions());
    out.append(',').appendUnsigned(board::Encoder2::invalidTransitions());
    out.append(',').appendUnsigned(board::Encoder3::invalidTransitions());
    uint16_t storms = 0;  // all edge sources together
    for (uint8_t source = 0; source < board::kEncoderEdgeSources; ++source) {
      storms = static_cast<uint16_t>(storms + board::encoderStorms(source));
    }
    out.appendField(PN_FLASH_STRING("encoder_storms"), storms);
    out.append(PN_FLASH_STRING(" pump="))
        .append(a.pump_.sequencer().isRunning() ? PN_FLASH_STRING("running")
                                                : PN_FLASH_STRING("idle"));
    appendRange(out, a.rangefinder_, board::rangefinderFitted());
    appendSensor(out, PN_FLASH_STRING("battery_v"), a.battery_, 2);
  } else if (index == 2) {
    const NavigatorCounters& n = a.navigator_.counters();
    const session::SessionCounters& c = a.session_.counters();
    out.append(PN_FLASH_STRING("mission"));
    out.append(PN_FLASH_STRING(" nav=")).append(navStateName(a.navigator_.state()));
    out.appendField(PN_FLASH_STRING("visited"), n.nodesVisited);
    out.appendField(PN_FLASH_STRING("skipped"), n.nodesSkipped);
    out.appendField(PN_FLASH_STRING("turns"), n.turnsCompleted);
    out.appendField(PN_FLASH_STRING("delivered"), c.delivered);
  } else if (index == 3) {
    // The session's half of the mission line (two lines: each is one console run's work).
    out.append(PN_FLASH_STRING("session"));
    out.appendField(PN_FLASH_STRING("held"), a.session_.heldRecords());
    out.appendField(PN_FLASH_STRING("store_refused"), a.recordsStoreRefused_);
    out.appendField(
        PN_FLASH_STRING("commands_refused"),
        static_cast<uint16_t>(a.session_.commandCounters().refused() + a.navigatorRefused_ +
                              a.navigator_.counters().commandsRefused));
    out.appendField(PN_FLASH_STRING("boot"), a.session_.bootId());
    out.append(PN_FLASH_STRING(" key="))
        .append(a.hasKey_ ? PN_FLASH_STRING("set") : PN_FLASH_STRING("none"));
    out.appendField(PN_FLASH_STRING("tx_errors"), a.transmitErrors_);
  } else {
    out.append(PN_FLASH_STRING("water"));
    for (uint8_t i = 0; i < kWaterSensorCount; ++i) {
      appendSensor(out, waterSensorName(i), a.waterSensors_[i], 2);
    }
  }
}

// ---- Console commands ------------------------------------------------------------------------
// A command line from the console (the bench's command source on the Mega board): a motion
// command replaces the one in force, as a rig frame does; the last one from either stays.
//   mission start | stop     the navigator takes over (from the map in force) / gives back
//   map ...                  the mission map (apps/robot/mission_map.hpp runMapCommand)
//   motion ...               a motion command (apps/robot/motion_console.hpp); ends a mission
void App::onConsoleLine(void* self, char* line, common::TextBuffer& reply) {
  App& a = app(self);
  if (line[0] == 'm' && line[1] == 'i' && line[2] == 's') {  // mission ...
    const char* word = line + 7;
    if (line[7 - 1] == ' ' && word[0] == 's' && word[1] == 't' && word[2] == 'a') {
      a.startMission();
      reply.append(PN_FLASH_STRING("ok mission started"));
    } else if (line[7 - 1] == ' ' && word[0] == 's' && word[1] == 't' && word[2] == 'o') {
      a.stopMission();
      a.motionCommand_ = {MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
      a.takeNewCommand();
      reply.append(PN_FLASH_STRING("ok mission stopped"));
    } else {
      reply.append(PN_FLASH_STRING("error: mission start | mission stop"));
    }
    return;
  }
  if (line[0] == 'm' && line[1] == 'a' && line[2] == 'p' && (line[3] == ' ' || line[3] == '\0')) {
    const MapAction action = runMapCommand(line, a.editMap_, reply);
    if (action == MapAction::Apply || action == MapAction::Save) {
      a.navigator_.setMap(a.editMap_);
    }
    if (action == MapAction::Save) {
      MapStore store;
      if (!store.save(a.editMap_)) {
        reply.clear();
        reply.append(PN_FLASH_STRING("error: map in force, not saved: the EEPROM is busy"));
      }
    }
    return;
  }
  if (runConsoleCommand(line, a.motionCommand_, a.turnGeometry_, reply)) {
    a.stopMission();
    a.takeNewCommand();
  }
}

MissionStatus App::missionStatus() const {
  MissionStatus s;
  s.isNavigating = isNavigating_;
  s.state = navigator_.state();
  s.navigator = navigator_.counters();
  s.session = session_.counters();
  s.failure = navigator_.failure();
  s.heldRecords = session_.heldRecords();
  s.commandVerdicts = session_.commandCounters();
  s.commandsRefused =
      static_cast<uint16_t>(session_.commandCounters().refused() + navigatorRefused_ +
                            navigator_.counters().commandsRefused);
  s.recordsStoreRefused = recordsStoreRefused_;
  s.samplesTaken = samplesTaken_;
  s.bootId = session_.bootId();
  s.hasKey = hasKey_;
  return s;
}

}  // namespace robot
