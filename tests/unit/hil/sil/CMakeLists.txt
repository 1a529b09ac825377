# tests/unit/hil/sil/CMakeLists.txt — the SIL runner's parts that need no firmware: control
# metrics, the coroutines the relay nodes run on.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(hil_sil_test
  SOURCES control_metrics_test.cpp coroutine_test.cpp ${CMAKE_SOURCE_DIR}/hil/sil/control_metrics.cpp
          ${CMAKE_SOURCE_DIR}/hil/sil/coroutine.cpp
  LIBRARIES pipenav_world)
