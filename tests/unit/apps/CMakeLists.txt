# tests/unit/apps/CMakeLists.txt — tests of the pure application logic.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(apps_common_test
  SOURCES common/text_buffer_test.cpp common/console_test.cpp common/status_report_test.cpp
          common/line_reader_test.cpp
  LIBRARIES pipenav_apps_common)

pipenav_add_gtest(apps_session_test SOURCES session/session_test.cpp
  LIBRARIES pipenav_apps_session)

pipenav_add_gtest(apps_relay_test SOURCES relay/relay_test.cpp
  LIBRARIES pipenav_apps_relay pipenav_apps_session pipenav_apps_common)

# The relay node's logic over avr::Eeprom and the robot's session, linked for the ATmega2560.
pipenav_add_avr_compile_test(relay_session_avr_link LINK
  SOURCES tests/compile/relay_avr.cpp apps/relay/relay_node.cpp apps/relay/relay_config.cpp
          apps/relay/relay_console.cpp apps/relay/uplink.cpp apps/session/speck_cmac.cpp
          apps/session/wire.cpp apps/session/command_auth.cpp apps/session/robot_session.cpp
          apps/session/boot_counter.cpp
          apps/common/text_buffer.cpp apps/common/line_reader.cpp drivers/avr/eeprom.cpp)
