# tests/unit/hil/CMakeLists.txt — the HIL frame protocol: codec tests, the .dbc against the table,
# and proof that the codec builds with avr-gcc as the firmware does.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(hil_protocol_test
  SOURCES protocol_test.cpp
  LIBRARIES pipenav_link)
# The .dbc test runs the real generator.
target_compile_definitions(hil_protocol_test PRIVATE
  PIPENAV_DBC_GEN_PATH="$<TARGET_FILE:pipenav-dbc-gen>")
add_dependencies(hil_protocol_test pipenav-dbc-gen)

# The same sources with the firmware's compiler and flags (the host build has no AVR target).
pipenav_add_avr_compile_test(hil_protocol_avr_compile SOURCES drivers/link/codec.cpp
                             drivers/link/slcan.cpp)

# SLCAN framing (drivers/link/slcan.cpp): good and malformed lines, replies, round trips.
pipenav_add_gtest(hil_slcan_test SOURCES slcan_test.cpp LIBRARIES pipenav_link)

# A third-party reader of the .dbc (Debian's python3-canmatrix), where it is installed.
execute_process(COMMAND /usr/bin/python3 -c "import canmatrix.formats"
                RESULT_VARIABLE canmatrix_missing OUTPUT_QUIET ERROR_QUIET)
if(canmatrix_missing EQUAL 0)
  add_test(NAME hil_protocol_dbc_canmatrix
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dbc_canmatrix_check.py ${PIPENAV_HIL_DBC})
else()
  message(STATUS "python3-canmatrix not installed: hil_protocol_dbc_canmatrix is not added")
endif()

# Which layer may include which (cmake/check_layering.cmake).
add_test(NAME layering_includes
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
