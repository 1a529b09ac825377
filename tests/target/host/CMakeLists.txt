# tests/target/host/CMakeLists.txt — host tools of the simavr tests (tests/target): the control
# trace recorder that test_control_trace.py compares the AVR build against.
# SPDX-License-Identifier: Apache-2.0
add_executable(control_trace_recorder control_trace_recorder.cpp)
target_compile_features(control_trace_recorder PRIVATE cxx_std_17)
target_link_libraries(control_trace_recorder PRIVATE pipenav_warnings)
target_include_directories(control_trace_recorder PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(control_trace_recorder PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(control_trace_recorder PRIVATE pipenav_apps_robot pipenav_drivers
                      pipenav_world)

# The recorded trace replayed through the controller: the product build, and the same control
# sources compiled a second time in double (Real = Duty = double) as the precision reference.
add_executable(control_trace_replay control_trace_replay.cpp)
target_compile_features(control_trace_replay PRIVATE cxx_std_17)
target_link_libraries(control_trace_replay PRIVATE pipenav_warnings)
target_include_directories(control_trace_replay PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(control_trace_replay PRIVATE pipenav_apps_robot)

add_executable(control_trace_replay_double control_trace_replay.cpp
               ${CMAKE_SOURCE_DIR}/apps/robot/control/attitude_observer.cpp
               ${CMAKE_SOURCE_DIR}/apps/robot/control/wheel_pid.cpp
               ${CMAKE_SOURCE_DIR}/apps/robot/control/stabiliser.cpp
               ${CMAKE_SOURCE_DIR}/apps/robot/control/motion_controller.cpp
               ${CMAKE_SOURCE_DIR}/apps/robot/control/health_monitor.cpp)
target_compile_features(control_trace_replay_double PRIVATE cxx_std_17)
# Deliberately double: float parameters and inputs are promoted, hence no -Wdouble-promotion.
target_link_libraries(control_trace_replay_double PRIVATE pipenav_warnings)
target_compile_definitions(control_trace_replay_double PRIVATE PIPENAV_CONTROL_DOUBLE_REFERENCE)
target_include_directories(control_trace_replay_double PRIVATE ${CMAKE_SOURCE_DIR})
