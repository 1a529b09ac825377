// apps/robot/main.cpp — composition root of the robot firmware: board + drivers + kernel + tasks.
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/console_service.hpp"
#include "apps/common/device_health.hpp"
#include "apps/robot/control/motion_controller.hpp"
#include "apps/robot/motion_command_frame.hpp"
#include "apps/robot/motion_console.hpp"
#include "apps/robot/sensor_fit.hpp"
#include "board.hpp"
#include "boards/robot_mega2560/task_budgets.hpp"  // generated from its board.json
#include "drivers/analog/sensor_channel.hpp"
#include "drivers/cc1200/radio_port.hpp"
#include "kernel/assert.hpp"
#include "kernel/port.hpp"
#include "kernel/scheduler.hpp"

namespace {

constexpr uint16_t kControlPeriodTicks = 5;  // 200 Hz: encoders in, control, motors out
constexpr float kControlPeriodS = kControlPeriodTicks / 1000.0f;
constexpr uint16_t kSensorPeriodTicks = 100;
/// Protects gears and bridges on a reversal (0 -> full duty in 25 ms) without slowing the
/// controller, whose own steps are far smaller.
constexpr uint16_t kMotorSlewPermillePerMs = 40;

// ---- Devices ----------------------------------------------------------------------------------
drivers::RadioPort<board::Radio> radio;
drivers::Cc1200Packet lastPacket;

board::Imu imu;
drivers::mpu6050::ImuSample imuSample = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 0.0f};
/// The IMU probe includes the chip's 100 ms reset; at boot the image waits this long at most
/// for a verdict so that the banner can report it.
constexpr uint16_t kImuBootVerdictMs = 250;

board::Motor1 motor1(kMotorSlewPermillePerMs);
board::Motor2 motor2(kMotorSlewPermillePerMs);
board::Motor3 motor3(kMotorSlewPermillePerMs);
board::Pump pump;

// Over the kernel's cycle counter: its 32-bit differences are wrap-safe (a microsecond clock
// derived from it would wrap at 2^28 and give a zero speed every 268 s).
drivers::EncoderSpeeds<3> wheelSpeeds(board::kEncoderCountsPerWheelRev,
                                      static_cast<float>(kernel::port::kCyclesPerSecond));
bool isImuSampleFresh = false;

// The observer checks samples against the ranges the IMU is configured with.
robot::MotionControllerConfig controllerConfig() {
  const drivers::mpu6050::Configuration& imuConfig = drivers::mpu6050::kControlLoopConfiguration;
  robot::MotionControllerConfig config;
  config.observer.accelRangeMps2 =
      drivers::mpu6050::accelMps2PerLsb(imuConfig.accelRange) * 32768.0f;
  config.observer.gyroRangeRadPerS =
      drivers::mpu6050::gyroRadPerSPerLsb(imuConfig.gyroRange) * 32768.0f;
  return config;
}

robot::MotionController controller(controllerConfig());
robot::MotionCommand motionCommand = {robot::MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
robot::TurnGeometry turnGeometry = robot::kBootTurnGeometry;
uint16_t refusedCommands = 0;  // ControlCommand frames with an impossible fitting geometry
robot::ControlOutputs controlOutputs;

drivers::SensorChannel waterSensors[robot::kWaterSensorCount] = {
    drivers::SensorChannel(robot::waterSensorCalibration(0)),
    drivers::SensorChannel(robot::waterSensorCalibration(1)),
    drivers::SensorChannel(robot::waterSensorCalibration(2)),
    drivers::SensorChannel(robot::waterSensorCalibration(3)),
    drivers::SensorChannel(robot::waterSensorCalibration(4))};
drivers::SensorChannel battery(robot::batteryCalibration());

// ---- Tasks ------------------------------------------------------------------------------------
void radioTask();
void imuTask();
void controlTask();
void sensorsTask();
void heartbeatTask() { board::StatusLed::toggle(); }
void consoleTask();

enum TaskIndex : uint8_t {
  kRadioTask,
  kImuTask,
  kControlTask,
  kSensorsTask,
  kHeartbeatTask,
  kConsoleTask
};

// name, function, period [ticks], offset [ticks], budget [us]. The budgets are the board's
// (boards/robot_mega2560/board.json, budgets.task_wcet_us), which scripts/analyze checks the
// measured worst runs against: interrupts that land in a run count (docs/analyze.md).
const kernel::TaskSpec kTasks[] = {
    {"radio", &radioTask, 10, 2, board::budget::kRadioUs},
    {"imu", &imuTask, 2, 0, board::budget::kImuUs},
    {"control", &controlTask, kControlPeriodTicks, 0, board::budget::kControlUs},
    {"sensors", &sensorsTask, kSensorPeriodTicks, 3, board::budget::kSensorsUs},
    {"heartbeat", &heartbeatTask, 500, 0, board::budget::kHeartbeatUs},
    {"console", &consoleTask, common::ConsoleService::kPeriodTicks, 1, board::budget::kConsoleUs},
};

kernel::Scheduler<sizeof kTasks / sizeof kTasks[0]> scheduler(kTasks);

void onRadioInterrupt() {
  radio.onInterrupt();
  scheduler.signal(kRadioTask);
}

// Latched INT: a change to high is a new sample; the change back (the read cleared it) is not.
void onImuInterrupt() {
  if (board::ImuInt::read()) {
    imu.notifyDataReady();
    scheduler.signal(kImuTask);
  }
}

// Every 2 ms, and at once on data-ready: moves the IMU's bus state machine on (a burst read takes
// ~0.5 ms on the wire, the task never waits for it) and converts a new sample.
void imuTask() {
  imu.update();
  if (imu.takeSample(imuSample)) {
    isImuSampleFresh = true;
  }
}

drivers::DeviceStatus imuStatus() {
  using drivers::mpu6050::Health;
  const uint8_t code = static_cast<uint8_t>(imu.lastBusError());
  switch (imu.health()) {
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

// The packets are not used yet: the radio session comes with the navigator.
void radioTask() { radio.service(lastPacket); }

// A command from the board's command source (the rig on the native board); the last one stays
// in force. Its fitting geometry goes to the turn generator before its phase takes effect in the
// next step; a command with an impossible geometry is refused and counted.
void takeMotionCommand() {
  board::ControlCommandFrame frame;
  if (!board::takeControlCommand(frame)) {
    return;
  }
  if (!robot::takeControlCommandFrame(frame, motionCommand, turnGeometry)) {
    if (refusedCommands < 0xFFFFU) {
      ++refusedCommands;
    }
    return;
  }
  controller.setTurnGeometry(turnGeometry.contactRadiusM(), turnGeometry.turnRadiusM());
  controller.commandIsNew();
}

// Every 5 ms: encoders and the newest IMU sample in, one control step (observer, LQR, three
// wheel PIDs, the phase logic), motors out. Idle keeps the bridges disarmed.
void controlTask() {
  takeMotionCommand();
  // An encoder edge source masked for a storm (docs/kernel.md, "Interrupt storms"): its counts
  // are not to be trusted, so the command falls back to Idle, whose step disarms the bridges,
  // and stays there until a new command after the source is back.
  if (board::serviceEncoderGuards() && motionCommand.phase != robot::MotionPhase::Idle) {
    motionCommand = {robot::MotionPhase::Idle, 0.0f, 0.0f, 0.0f};
    controller.commandIsNew();
  }
  const uint32_t now = kernel::port::cycles();
  const int32_t counts[3] = {board::Encoder1::count(), board::Encoder2::count(),
                             board::Encoder3::count()};

  robot::ControlInputs in;
  wheelSpeeds.update(counts, now, in.wheelRadPerS);
  in.command = motionCommand;
  for (uint8_t i = 0; i < 3; ++i) {
    in.accelMps2[i] = imuSample.accelMps2[i];
    in.gyroRadPerS[i] = imuSample.gyroRadPerS[i];
  }
  in.imuFresh = isImuSampleFresh;
  isImuSampleFresh = false;
  in.batteryV = battery.status() == drivers::SensorStatus::Ok ? battery.value() : 12.0f;
  controlOutputs = controller.step(in, kControlPeriodS);

  if (controlOutputs.armBridges) {
    board::Motors::arm();
  } else {
    board::Motors::failsafe();
  }
  motor1.setTarget(static_cast<int16_t>(controlOutputs.duty[0] * 1000.0f));
  motor2.setTarget(static_cast<int16_t>(controlOutputs.duty[1] * 1000.0f));
  motor3.setTarget(static_cast<int16_t>(controlOutputs.duty[2] * 1000.0f));
  motor1.update(kControlPeriodTicks);
  motor2.update(kControlPeriodTicks);
  motor3.update(kControlPeriodTicks);
}

void sensorsTask() {
  constexpr float kElapsedS = kSensorPeriodTicks / 1000.0f;
  for (uint8_t i = 0; i < robot::kWaterSensorCount; ++i) {
    waterSensors[i].update(board::Adc::result(i), board::Adc::kFullScale, kElapsedS);
  }
  battery.update(board::Adc::result(board::kBatteryAdcIndex), board::Adc::kFullScale, kElapsedS);
  board::Adc::startSweep();  // ready, 10 ms from now, for the next run
  pump.update(kernel::SchedulerCore::nowTicks());
}

// ---- Status lines ----------------------------------------------------------------------------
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

void appendDeviceHealth(common::TextBuffer& out) {
  common::appendDeviceStatus(out, PN_FLASH_STRING("radio"), radio.status());
  common::appendDeviceStatus(out, PN_FLASH_STRING("imu"), imuStatus());
}

void formatDeviceLines(common::TextBuffer& out, uint8_t index) {
  if (index == 0) {
    out.append(PN_FLASH_STRING("devices"));
    appendDeviceHealth(out);
    out.appendField(PN_FLASH_STRING("radio_rx"), radio.packetsReceived());
    out.append(PN_FLASH_STRING(" motors="))
        .append(board::Motors::isArmed() ? PN_FLASH_STRING("armed") : PN_FLASH_STRING("disarmed"));
    out.append(PN_FLASH_STRING(" phase="))
        .appendUnsigned(static_cast<uint8_t>(controlOutputs.phase));
    out.appendField(PN_FLASH_STRING("fault"), static_cast<uint8_t>(controlOutputs.fault));
    out.appendField(PN_FLASH_STRING("commands_refused"), refusedCommands);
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
        .append(pump.sequencer().isRunning() ? PN_FLASH_STRING("running")
                                             : PN_FLASH_STRING("idle"));
    appendSensor(out, PN_FLASH_STRING("battery_v"), battery, 2);
  } else {
    out.append(PN_FLASH_STRING("water"));
    for (uint8_t i = 0; i < robot::kWaterSensorCount; ++i) {
      appendSensor(out, robot::waterSensorName(i), waterSensors[i], 2);
    }
  }
}

// ---- Console commands ------------------------------------------------------------------------
// A command line from the console (the bench's command source on the Mega board): a motion
// command replaces the one in force, as a rig frame does; the last one from either stays.
void onConsoleLine(char* line, common::TextBuffer& reply) {
  if (robot::runConsoleCommand(line, motionCommand, turnGeometry, reply)) {
    controller.setTurnGeometry(turnGeometry.contactRadiusM(), turnGeometry.turnRadiusM());
    controller.commandIsNew();
  }
}

common::ConsoleService consoleService(&board::consoleWrite, scheduler, {2, &formatDeviceLines},
                                      &board::consoleRead, &onConsoleLine,
                                      &board::consoleInputLost);

void consoleTask() { consoleService.run(); }

}  // namespace

PN_BOARD_RADIO_ISR(onRadioInterrupt)
PN_BOARD_IMU_ISR(onImuInterrupt)

int main(int argc, char** argv) {
  board::initialize(argc, argv);
  motor1.initialize();
  motor2.initialize();
  motor3.initialize();
  pump.initialize();
  if (radio.start()) {
    board::enableRadioInterrupt();
  }
  board::enableImuInterrupt();
  imu.start();
  for (uint16_t ms = 0;
       ms < kImuBootVerdictMs && imu.health() == drivers::mpu6050::Health::Starting; ++ms) {
    imu.update();
    kernel::port::delayUs(1000);
  }
  controller.setTurnGeometry(turnGeometry.contactRadiusM(), turnGeometry.turnRadiusM());
  consoleService.sendBanner("robot", board::kName, kernel::port::resetFlags(),
                            kernel::lastAssertId(), &appendDeviceHealth);
  scheduler.start();
  scheduler.run();
  return 0;
}
