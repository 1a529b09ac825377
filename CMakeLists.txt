# CMakeLists.txt — pipenav top level: one configure per target (robot, relay, native, host).
# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(pipenav VERSION 0.1.0 LANGUAGES C CXX ASM)

set(PIPENAV_TARGET "host" CACHE STRING
    "What this build tree makes: robot, robot_hil, relay, native or host")
set_property(CACHE PIPENAV_TARGET PROPERTY STRINGS robot robot_hil relay native host)
# The fuzz preset: host build with clang's libFuzzer and sanitizers (tests/fuzz, docs/fuzzing.md).
option(PIPENAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(PIPENAV_TARGET MATCHES "^(robot|robot_hil|relay)$")
  if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
    message(FATAL_ERROR "PIPENAV_TARGET=${PIPENAV_TARGET} needs the AVR toolchain: "
                        "configure with the '${PIPENAV_TARGET}' preset (cmake/avr-gcc.cmake)")
  endif()
  set(PIPENAV_AVR ON)
elseif(PIPENAV_TARGET MATCHES "^(native|host)$")
  set(PIPENAV_AVR OFF)
  # The Python module (hil/python) links the firmware's host libraries (the relay nodes of a rig
  # run are the real relay firmware), and a shared module takes only position-independent code.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
else()
  message(FATAL_ERROR
          "PIPENAV_TARGET must be robot, robot_hil, relay, native or host, not '${PIPENAV_TARGET}'")
endif()

# C++14 is the language of all firmware code (avr-gcc 5.4 defaults to C++98); host tools and
# tests ask for C++17 per target.
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(PipenavFirmware)

add_subdirectory(kernel)
add_subdirectory(drivers)
add_subdirectory(apps)
add_subdirectory(boards)

if(PIPENAV_TARGET STREQUAL "robot")
  add_subdirectory(tests/target/avr)
endif()

if(PIPENAV_TARGET STREQUAL "host")
  enable_testing()
  include(PipenavTesting)
  add_subdirectory(hil)
  add_subdirectory(tests)
endif()
