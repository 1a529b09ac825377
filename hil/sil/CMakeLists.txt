# hil/sil/CMakeLists.txt — pipenav-sil: the robot firmware, a relay firmware per relay node and
# the world model in one process, lock-step; and pipenav_sil_core, the pieces the HIL rig's world
# side (hil/python RigSession) shares with it.
# SPDX-License-Identifier: Apache-2.0
set(firmware_options "-std=c++14;-fno-exceptions;-fno-rtti;-fno-threadsafe-statics;-Wdouble-promotion")

add_library(pipenav_sil_core STATIC world_link.cpp control_metrics.cpp
            report.cpp mission_report.cpp mission_log.cpp relay_nodes.cpp coroutine.cpp
            ${CMAKE_SOURCE_DIR}/apps/relay/app.cpp)
target_compile_features(pipenav_sil_core PRIVATE cxx_std_17)
target_include_directories(pipenav_sil_core PUBLIC ${CMAKE_SOURCE_DIR})
# The relay firmware is compiled as the native build compiles it (C++14, firmware options).
set_source_files_properties(${CMAKE_SOURCE_DIR}/apps/relay/app.cpp PROPERTIES
  COMPILE_OPTIONS "${firmware_options}")
target_link_libraries(pipenav_sil_core PRIVATE pipenav_warnings)
target_link_libraries(pipenav_sil_core PUBLIC pipenav_world pipenav_link pipenav_board_native
                      pipenav_apps_common pipenav_apps_relay)

# A scenario's mission map for the robot, and the kinematic mission around the real navigator
# (the navigator tests and pipenav-stop-bench: docs/navigator.md).
add_library(pipenav_mission_sim STATIC mission_sim.cpp)
target_compile_features(pipenav_mission_sim PUBLIC cxx_std_17)
target_include_directories(pipenav_mission_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pipenav_mission_sim PUBLIC pipenav_apps_robot pipenav_world
                      PRIVATE pipenav_warnings)

add_executable(pipenav-sil sil_main.cpp ${CMAKE_SOURCE_DIR}/apps/robot/app.cpp)
target_compile_features(pipenav-sil PRIVATE cxx_std_17)
target_link_libraries(pipenav-sil PRIVATE pipenav_warnings)
set_source_files_properties(${CMAKE_SOURCE_DIR}/apps/robot/app.cpp PROPERTIES
  COMPILE_OPTIONS "${firmware_options}")
target_link_libraries(pipenav-sil PRIVATE pipenav_sil_core pipenav_apps_robot pipenav_mission_sim)
