// apps/robot/app.hpp — the robot firmware as one object over its board: devices, task table,
// control state and console. An image makes one (apps/robot/main.cpp); the SIL makes one on a
// native board instance of its own. Compiled per board (it includes that board's board.hpp).
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdint.h>

#include "apps/common/console_service.hpp"
#include "apps/robot/control/motion_controller.hpp"
#include "apps/robot/motion_command_frame.hpp"
#include "apps/robot/sensor_fit.hpp"
#include "board.hpp"
#include "drivers/analog/sensor_channel.hpp"
#include "drivers/cc1200/radio_port.hpp"
#include "drivers/encoder/quadrature.hpp"
#include "kernel/scheduler.hpp"

namespace robot {

class App {
 public:
  App();

  /// Brings the devices up (radio, IMU with its boot verdict, motors, pump), queues the banner
  /// and runs the scheduler: for ever on the target, until the virtual clock stops on the host.
  void run();

  /// The radio's GPIO0 and the IMU's INT interrupt bodies (the board calls them).
  static void onRadioInterrupt(void* self);
  static void onImuInterrupt(void* self);

 private:
  enum TaskIndex : uint8_t {
    kRadioTask,
    kImuTask,
    kControlTask,
    kSensorsTask,
    kHeartbeatTask,
    kConsoleTask,
    kTaskCount
  };
  static const kernel::TaskSpec kTasks[kTaskCount];

  // Task bodies (kernel::TaskFunction: `self` is the App).
  static void radioTask(void* self);
  static void imuTask(void* self);
  static void controlTask(void* self);
  static void sensorsTask(void* self);
  static void heartbeatTask(void* self);
  static void consoleTask(void* self);

  void serviceRadio();
  void serviceImu();
  void control();
  void sampleSensors();
  void takeMotionCommand();
  void takeNewCommand();
  drivers::DeviceStatus imuStatus() const;

  // Console callbacks (`self` is the App).
  static void appendDeviceHealth(void* self, common::TextBuffer& out);
  static void formatDeviceLines(void* self, common::TextBuffer& out, uint8_t index);
  static void onConsoleLine(void* self, char* line, common::TextBuffer& reply);

  drivers::RadioPort<board::Radio> radio_;
  drivers::Cc1200Packet lastPacket_;

  board::Imu imu_;
  drivers::mpu6050::ImuSample imuSample_;
  bool isImuSampleFresh_ = false;

  board::Motor1 motor1_;
  board::Motor2 motor2_;
  board::Motor3 motor3_;
  board::Pump pump_;
  drivers::EncoderSpeeds<3> wheelSpeeds_;

  MotionController controller_;
  MotionCommand motionCommand_;
  TurnGeometry turnGeometry_;
  uint16_t refusedCommands_ = 0;  // ControlCommand frames with an impossible fitting geometry
  ControlOutputs controlOutputs_;

  drivers::SensorChannel waterSensors_[kWaterSensorCount];
  drivers::SensorChannel battery_;

  kernel::Scheduler<kTaskCount> scheduler_;
  common::ConsoleService consoleService_;
};

/// The image's one App, defined by main.cpp (app.cpp says how the AVR's tasks reach it).
extern App image;

}  // namespace robot
