# tests/unit/kernel/CMakeLists.txt — kernel tests on the host port's virtual clock.
# SPDX-License-Identifier: Apache-2.0
pipenav_add_gtest(kernel_test
  SOURCES scheduler_test.cpp machine_test.cpp spsc_ring_test.cpp reset_cause_test.cpp
  LIBRARIES pipenav_kernel)
