# tests/unit/apps/robot/CMakeLists.txt — tests of the robot's motion controller: observer, wheel
# PIDs, LQR stabiliser, phases, the closed loop against the world model, and the command frame.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(apps_robot_control_test
  SOURCES control/attitude_observer_test.cpp control/wheel_pid_test.cpp
          control/stabiliser_test.cpp control/motion_controller_test.cpp
          control/health_monitor_test.cpp control/closed_loop_test.cpp
          motion_command_frame_test.cpp
  LIBRARIES pipenav_apps_robot pipenav_drivers pipenav_world)
target_compile_definitions(apps_robot_control_test PRIVATE
  PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

pipenav_add_gtest(apps_robot_console_test SOURCES motion_console_test.cpp
  LIBRARIES pipenav_apps_robot pipenav_apps_common)
