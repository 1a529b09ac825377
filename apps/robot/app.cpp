// apps/robot/app.cpp — the robot firmware's tasks, interrupt bodies and console (app.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/robot/app.hpp"

#include "apps/common/device_health.hpp"
#include "apps/robot/motion_console.hpp"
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

// The observer checks samples against the ranges the IMU is configured with.
MotionControllerConfig controllerConfig() {
  const drivers::mpu6050::Configuration& imuConfig = drivers::mpu6050::kControlLoopConfiguration;
  MotionControllerConfig config;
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
      scheduler_(kTasks, this),
      consoleService_(&board::consoleWrite, scheduler_, {2, &App::formatDeviceLines},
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
  scheduler_.start();
  scheduler_.run();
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
// The packets are not used yet: the radio session comes with the navigator.
__attribute__((always_inline)) inline void App::serviceRadio() { radio_.service(lastPacket_); }

// Every 2 ms, and at once on data-ready: moves the IMU's bus state machine on (a burst read takes
// ~0.5 ms on the wire, the task never waits for it) and converts a new sample.
__attribute__((always_inline)) inline void App::serviceImu() {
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
  takeNewCommand();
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
  board::Adc::startSweep();  // ready, 10 ms from now, for the next run
  pump_.update(kernel::SchedulerCore::nowTicks());
}

// ---- Task functions (kernel::TaskFunction) ---------------------------------------------------
void App::radioTask(void* self) { app(self).serviceRadio(); }
void App::imuTask(void* self) { app(self).serviceImu(); }
void App::controlTask(void* self) { app(self).control(); }
void App::sensorsTask(void* self) { app(self).sampleSensors(); }
void App::heartbeatTask(void*) { board::StatusLed::toggle(); }
void App::consoleTask(void* self) { app(self).consoleService_.run(); }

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
    appendSensor(out, PN_FLASH_STRING("battery_v"), a.battery_, 2);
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
void App::onConsoleLine(void* self, char* line, common::TextBuffer& reply) {
  App& a = app(self);
  if (runConsoleCommand(line, a.motionCommand_, a.turnGeometry_, reply)) {
    a.takeNewCommand();
  }
}

}  // namespace robot
