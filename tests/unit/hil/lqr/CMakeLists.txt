# tests/unit/hil/lqr/CMakeLists.txt — LQR design tests: our DARE solver and ZOH, the linear tilt
# model against hil/sim's plant, the committed gains header, SciPy's solve_discrete_are, avr-g++.
# SPDX-License-Identifier: Apache-2.0

# pipenav_add_gtest's steps with a "lqr." prefix on the discovered names, so that
# `ctest -R lqr` selects all of this design's tests (ctest's -R is case-sensitive).
add_executable(hil_lqr_test lqr_test.cpp tilt_model_test.cpp)
target_compile_features(hil_lqr_test PRIVATE cxx_std_17)
target_link_libraries(hil_lqr_test PRIVATE pipenav_warnings)
target_include_directories(hil_lqr_test PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(hil_lqr_test PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(hil_lqr_test PRIVATE pipenav_lqr GTest::gmock GTest::gtest_main)
gtest_discover_tests(hil_lqr_test TEST_PREFIX "lqr." DISCOVERY_TIMEOUT 30)

# The committed header equals what the tool writes now (regenerate: docs/control-design.md).
add_test(NAME lqr_gains_header_is_current
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:pipenav-lqr-design> -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/lqr_gains.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_gains_header.cmake)

# Our DARE solution and gain against SciPy (Debian's python3-scipy, python3-pytest).
add_test(NAME lqr_against_scipy
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
          ${CMAKE_CURRENT_SOURCE_DIR}/test_lqr_against_scipy.py)
set_tests_properties(lqr_against_scipy PROPERTIES
  ENVIRONMENT "PIPENAV_LQR_DESIGN=$<TARGET_FILE:pipenav-lqr-design>")

# The generated header with the firmware's compiler and flags, read as the controller will.
pipenav_add_avr_compile_test(lqr_gains_avr_compile
  SOURCES tests/unit/hil/lqr/lqr_gains_avr_check.cpp)
