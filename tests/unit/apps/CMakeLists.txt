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
