# hil/sim/CMakeLists.txt — pipenav_world, the C++/Eigen world model (plant, pipe network, sensors,
# radio channel), and pipenav-world-bench, its physics-step benchmark.
# SPDX-License-Identifier: Apache-2.0
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

add_library(pipenav_world STATIC
  battery.cpp
  faults.cpp
  gear_motor.cpp
  pipe_network.cpp
  plant.cpp
  radio_channel.cpp
  robot_params.cpp
  scenario.cpp
  sensors.cpp
  world.cpp
  yaml_fields.cpp)
target_compile_features(pipenav_world PUBLIC cxx_std_17)
target_link_libraries(pipenav_world PRIVATE pipenav_warnings)
target_include_directories(pipenav_world PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(pipenav_world PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(pipenav_world PUBLIC Eigen3::Eigen yaml-cpp)

find_package(benchmark REQUIRED)
add_executable(pipenav-world-bench world_bench.cpp)
target_compile_features(pipenav-world-bench PRIVATE cxx_std_17)
target_link_libraries(pipenav-world-bench PRIVATE pipenav_warnings)
target_compile_definitions(pipenav-world-bench PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(pipenav-world-bench PRIVATE pipenav_world benchmark::benchmark)
