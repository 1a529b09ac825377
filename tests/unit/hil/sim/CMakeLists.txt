# tests/unit/hil/sim/CMakeLists.txt — world-model tests: motor, drag, friction, radio, energy,
# determinism, YAML errors, route and mission map, turning.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(hil_sim_test
  SOURCES gear_motor_test.cpp flow_test.cpp plant_test.cpp radio_channel_test.cpp
          battery_test.cpp scenario_test.cpp strict_input_test.cpp faults_test.cpp world_test.cpp turn_test.cpp
          sensors_test.cpp
  LIBRARIES pipenav_world)
target_compile_definitions(hil_sim_test PRIVATE
  PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HIL_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
