# cmake/PipenavTesting.cmake — GoogleTest/GoogleMock from Debian and one helper to add a test.
# SPDX-License-Identifier: Apache-2.0
find_package(GTest REQUIRED)
include(GoogleTest)

# pipenav_add_gtest(NAME SOURCES ... LIBRARIES ...): a C++17 GoogleTest executable in ctest.
function(pipenav_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_link_libraries(${name} PRIVATE pipenav_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBRARIES} GTest::gmock GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

# pipenav_add_avr_compile_test(NAME SOURCES ...): a test that compiles (and links, when a source
# has main()) the given sources with avr-g++ and the firmware's flags, so code that only the host
# build uses so far is proven for the target too. Skipped with a message when avr-g++ is absent.
find_program(PIPENAV_AVR_GXX avr-g++)
function(pipenav_add_avr_compile_test name)
  cmake_parse_arguments(T "LINK" "" "SOURCES" ${ARGN})
  if(NOT PIPENAV_AVR_GXX)
    message(STATUS "avr-g++ not found: ${name} is not added")
    return()
  endif()
  # The ATmega2560 of the robot board (its board.json), with the firmware's flags.
  file(READ ${CMAKE_SOURCE_DIR}/boards/robot_mega2560/board.json board_facts)
  string(JSON mcu GET "${board_facts}" mcu)
  string(JSON f_cpu GET "${board_facts}" f_cpu_hz)
  set(flags -mmcu=${mcu} ${PIPENAV_AVR_COMPILE_TEST_OPTIONS} -DF_CPU=${f_cpu}UL
      -DPIPENAV_FW_VERSION="test" -I${CMAKE_SOURCE_DIR}
      -I${CMAKE_SOURCE_DIR}/drivers/link/include)
  set(paths "")
  foreach(source IN LISTS T_SOURCES)
    list(APPEND paths ${CMAKE_SOURCE_DIR}/${source})
  endforeach()
  if(T_LINK)
    add_test(NAME ${name} COMMAND ${PIPENAV_AVR_GXX} ${flags} -Wl,--gc-sections ${paths}
                                  -o ${CMAKE_CURRENT_BINARY_DIR}/${name}.elf)
  else()
    add_test(NAME ${name} COMMAND ${PIPENAV_AVR_GXX} ${flags} -fsyntax-only ${paths})
  endif()
endfunction()
