# hil/sil/CMakeLists.txt — pipenav-sil: the robot firmware and the world model in one process,
# lock-step.
# SPDX-License-Identifier: Apache-2.0
add_executable(pipenav-sil sil_main.cpp world_link.cpp minimal_advertiser.cpp control_metrics.cpp
               report.cpp
               ${CMAKE_SOURCE_DIR}/apps/robot/main.cpp)
target_compile_features(pipenav-sil PRIVATE cxx_std_17)
target_link_libraries(pipenav-sil PRIVATE pipenav_warnings)
target_include_directories(pipenav-sil PRIVATE ${CMAKE_SOURCE_DIR})
# The firmware's main() joins this program under another name; the rest of apps/robot/main.cpp
# is compiled as the native build compiles it (C++14, firmware options).
set_source_files_properties(${CMAKE_SOURCE_DIR}/apps/robot/main.cpp PROPERTIES
  COMPILE_DEFINITIONS main=pipenavRobotMain
  COMPILE_OPTIONS "-std=c++14;-fno-exceptions;-fno-rtti;-fno-threadsafe-statics;-Wdouble-promotion")
target_link_libraries(pipenav-sil PRIVATE pipenav_world pipenav_link pipenav_board_native
                      pipenav_apps_common pipenav_apps_robot)
