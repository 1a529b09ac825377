# hil/protocol/CMakeLists.txt — the HIL frame codec (firmware-safe C++14) and the .dbc generator.
# SPDX-License-Identifier: Apache-2.0
# Firmware code: built with the firmware's options, so the host build proves what the AVR build
# will see (tests/unit/hil also compiles it with avr-g++).
pipenav_firmware_library(pipenav_hil_protocol SOURCES codec.cpp)

add_executable(pipenav-dbc-gen dbc_gen.cpp)
target_compile_features(pipenav-dbc-gen PRIVATE cxx_std_17)
target_link_libraries(pipenav-dbc-gen PRIVATE pipenav_warnings)
target_include_directories(pipenav-dbc-gen PRIVATE ${CMAKE_SOURCE_DIR})

# The .dbc of this build: build/host/hil/protocol/pipenav_hil.dbc (not committed).
set(PIPENAV_HIL_DBC ${CMAKE_CURRENT_BINARY_DIR}/pipenav_hil.dbc CACHE INTERNAL "generated .dbc")
add_custom_command(OUTPUT ${PIPENAV_HIL_DBC}
  COMMAND pipenav-dbc-gen ${PIPENAV_HIL_DBC}
  DEPENDS pipenav-dbc-gen
  COMMENT "Generating pipenav_hil.dbc from hil/protocol/frames.hpp"
  VERBATIM)
add_custom_target(pipenav_hil_dbc ALL DEPENDS ${PIPENAV_HIL_DBC})
