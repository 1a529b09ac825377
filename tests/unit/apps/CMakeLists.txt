# tests/unit/apps/CMakeLists.txt — tests of the pure application logic.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(apps_common_test
  SOURCES common/text_buffer_test.cpp common/console_test.cpp common/status_report_test.cpp
          common/line_reader_test.cpp
  LIBRARIES pipenav_apps_common)
