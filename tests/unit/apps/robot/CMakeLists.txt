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

# The navigator: mission map, stop estimator, state machine, sampler, and the kinematic mission
# over the scenarios' networks (hil/sil/mission_sim.*), which pipenav-stop-bench also runs.

pipenav_add_gtest(apps_robot_navigator_test
  SOURCES mission_map_test.cpp stop_estimator_test.cpp navigator_test.cpp sampler_test.cpp
          mission_scenario_test.cpp
  LIBRARIES pipenav_mission_sim pipenav_apps_robot pipenav_apps_common pipenav_drivers)
target_compile_definitions(apps_robot_navigator_test PRIVATE
  PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(pipenav-stop-bench stop_bench.cpp)
target_link_libraries(pipenav-stop-bench PRIVATE pipenav_mission_sim pipenav_warnings)
target_compile_definitions(pipenav-stop-bench PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
