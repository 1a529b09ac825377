# cmake/PipenavFirmware.cmake — compile flags shared by all firmware code and the AVR image rules.
# SPDX-License-Identifier: Apache-2.0

# Two interface targets:
# - pipenav_firmware_flags: what users of firmware code need too (include root, F_CPU, version);
#   firmware libraries pass it on PUBLIC.
# - pipenav_firmware_options: how firmware code itself is compiled, PRIVATE to each firmware
#   library and image, so that host tests (C++17, exceptions) are not built like firmware.
# Firmware (kernel, drivers, apps, boards) is C++14 on both compilers so that nothing newer
# creeps into code that avr-gcc 5.4 must build.
# One list of warning flags for everything pipenav compiles (firmware, host tools, tests):
# pipenav_warnings for host targets, PIPENAV_FIRMWARE_COMPILE_OPTIONS (below) for firmware code
# and the avr-g++ compile tests.
set(PIPENAV_WARNING_FLAGS -Wall -Wextra -Wshadow -Werror)
add_library(pipenav_warnings INTERFACE)
target_compile_options(pipenav_warnings INTERFACE ${PIPENAV_WARNING_FLAGS})

# How firmware code is compiled, on both compilers (the compile tests of the host build pass the
# same list to avr-g++ directly).
set(PIPENAV_FIRMWARE_COMPILE_OPTIONS
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>
    -ffunction-sections -fdata-sections ${PIPENAV_WARNING_FLAGS} -Wdouble-promotion)
set(PIPENAV_AVR_COMPILE_TEST_OPTIONS -std=c++14 -Os -fno-exceptions -fno-rtti
    -fno-threadsafe-statics -ffunction-sections -fdata-sections ${PIPENAV_WARNING_FLAGS}
    -Wdouble-promotion)

# The board's facts (boards/<board>/board.json): part and clock for the AVR images, read once.
if(PIPENAV_AVR)
  # The HIL variant of the robot runs on the robot's Arduino Mega 2560: the same part and clock.
  set(board_name ${PIPENAV_TARGET})
  if(PIPENAV_TARGET STREQUAL "robot_hil")
    set(board_name robot)
  endif()
  set(board_json ${CMAKE_SOURCE_DIR}/boards/${board_name}_mega2560/board.json)
  file(READ ${board_json} board_facts)
  string(JSON PIPENAV_MCU GET "${board_facts}" mcu)
  string(JSON PIPENAV_F_CPU GET "${board_facts}" f_cpu_hz)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${board_json})
  message(STATUS "pipenav board ${PIPENAV_TARGET}: ${PIPENAV_MCU} at ${PIPENAV_F_CPU} Hz (${board_json})")
endif()

# pipenav_task_budgets(BOARD): generates boards/BOARD/task_budgets.hpp under the build tree's
# generated/ folder (on every firmware target's include path) from the budgets.task_wcet_us of
# boards/BOARD/board.json, one constant per task: board::budget::kControlUs for "control". The
# task tables take their budgets from there, so the figure the kernel counts overruns against
# and the one scripts/analyze checks are one number. Every build tree makes both boards' headers
# (the native board and the SIL runner build the robot and relay apps too).
function(pipenav_task_budgets board)
  set(json_path ${CMAKE_SOURCE_DIR}/boards/${board}/board.json)
  file(READ ${json_path} facts)
  string(JSON count LENGTH "${facts}" budgets task_wcet_us)
  set(text "// boards/${board}/task_budgets.hpp — generated from boards/${board}/board.json by CMake.\n")
  string(APPEND text "#pragma once\n#include <stdint.h>\nnamespace board {\nnamespace budget {\n")
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON task MEMBER "${facts}" budgets task_wcet_us ${i})
    string(JSON us GET "${facts}" budgets task_wcet_us ${task})
    string(SUBSTRING ${task} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${task} 1 -1 rest)
    string(APPEND text "constexpr uint16_t k${first}${rest}Us = ${us};\n")
  endforeach()
  string(APPEND text "}  // namespace budget\n}  // namespace board\n")
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/boards/${board}/task_budgets.hpp
       CONTENT "${text}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${json_path})
endfunction()
pipenav_task_budgets(robot_mega2560)
pipenav_task_budgets(relay_mega2560)

add_library(pipenav_firmware_flags INTERFACE)
target_include_directories(pipenav_firmware_flags INTERFACE ${CMAKE_SOURCE_DIR}
                           ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(pipenav_firmware_flags INTERFACE
  PIPENAV_FW_VERSION="${PROJECT_VERSION}")
if(PIPENAV_AVR)
  target_compile_definitions(pipenav_firmware_flags INTERFACE F_CPU=${PIPENAV_F_CPU}UL)
  target_compile_options(pipenav_firmware_flags INTERFACE -mmcu=${PIPENAV_MCU})
  target_link_options(pipenav_firmware_flags INTERFACE -mmcu=${PIPENAV_MCU})
else()
  target_compile_definitions(pipenav_firmware_flags INTERFACE F_CPU=16000000UL PIPENAV_HOST=1)
endif()

add_library(pipenav_firmware_options INTERFACE)
target_compile_options(pipenav_firmware_options INTERFACE ${PIPENAV_FIRMWARE_COMPILE_OPTIONS})
if(PIPENAV_AVR)
  target_compile_options(pipenav_firmware_options INTERFACE -fstack-usage)
endif()

# pipenav_firmware_library(NAME SOURCES... [LIBRARIES ...]): a static library of firmware code.
function(pipenav_firmware_library name)
  cmake_parse_arguments(LIB "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} STATIC ${LIB_SOURCES})
  target_link_libraries(${name} PUBLIC pipenav_firmware_flags ${LIB_LIBRARIES}
                        PRIVATE pipenav_firmware_options)
endfunction()

if(PIPENAV_AVR)
  find_program(PIPENAV_AVRDUDE avrdude DOC "avrdude used by the flash target")
  if(NOT PIPENAV_AVRDUDE)
    set(PIPENAV_AVRDUDE avrdude)
  endif()
  # Debian's interpreter (the python3 on PATH may be another one): scripts/analyze --stack-txt.
  find_program(PIPENAV_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  set(PIPENAV_FLASH_PORT "/dev/ttyACM0" CACHE STRING "Serial port of the Arduino Mega 2560 bootloader")
  set(PIPENAV_FLASH_BAUD "115200" CACHE STRING "Bootloader baud rate (stk500v2 on the Mega: 115200)")

  # pipenav_avr_test_image(NAME SOURCES ... LIBRARIES ...): an ELF for the simavr tests only.
  function(pipenav_avr_test_image name)
    cmake_parse_arguments(IMG "" "" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(${name} ${IMG_SOURCES})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} SUFFIX ".elf")
    target_link_libraries(${name} PRIVATE ${IMG_LIBRARIES} pipenav_firmware_flags
                          pipenav_firmware_options)
    target_link_options(${name} PRIVATE -Wl,--gc-sections)
  endfunction()

  # pipenav_avr_image(NAME SOURCES ... LIBRARIES ...)
  # Links build/<preset>/NAME.elf and writes NAME.hex, NAME.map, NAME.stack.txt (this image's
  # functions: frame from -fstack-usage and the disassembly, depth with callees; scripts/analyze
  # --stack-txt) and prints flash/RAM use. Adds the target `flash` that programs NAME.hex.
  function(pipenav_avr_image name)
    cmake_parse_arguments(IMG "" "" "SOURCES;LIBRARIES" ${ARGN})
    set(out ${CMAKE_BINARY_DIR}/${name})
    add_executable(${name} ${IMG_SOURCES})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} SUFFIX ".elf")
    target_link_libraries(${name} PRIVATE ${IMG_LIBRARIES} pipenav_firmware_flags
                          pipenav_firmware_options)
    target_link_options(${name} PRIVATE
      -Wl,--gc-sections -Wl,-Map=${out}.map
      -Wl,--print-memory-usage)
    add_custom_command(TARGET ${name} POST_BUILD
      COMMAND ${CMAKE_OBJCOPY} -O ihex -R .eeprom $<TARGET_FILE:${name}>
              ${out}.hex
      COMMAND ${AVR_SIZE} --format=avr --mcu=${PIPENAV_MCU} $<TARGET_FILE:${name}>
      COMMAND ${PIPENAV_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/analyze --stack-txt ${out}.stack.txt
              $<TARGET_FILE:${name}>
      BYPRODUCTS ${out}.hex ${out}.map ${out}.stack.txt
      VERBATIM)
    add_custom_target(flash
      COMMAND ${PIPENAV_AVRDUDE} -c wiring -p m2560 -P ${PIPENAV_FLASH_PORT}
              -b ${PIPENAV_FLASH_BAUD} -D -U flash:w:${out}.hex:i
      DEPENDS ${name}
      COMMENT "Programming ${name}.hex through the Mega 2560 bootloader on ${PIPENAV_FLASH_PORT}"
      VERBATIM)
  endfunction()
endif()
