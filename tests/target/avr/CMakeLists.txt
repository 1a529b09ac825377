# tests/target/avr/CMakeLists.txt — small AVR images that the simavr tests (tests/target) run.
# SPDX-License-Identifier: Apache-2.0
pipenav_avr_test_image(pipenav-reset-test SOURCES reset_image.cpp
                       LIBRARIES pipenav_board_robot_mega2560 pipenav_apps_common)
pipenav_avr_test_image(pipenav-isr-bench SOURCES isr_bench_image.cpp
                       LIBRARIES pipenav_board_robot_mega2560 pipenav_drivers)
pipenav_avr_test_image(pipenav-peripherals-test SOURCES peripherals_image.cpp
                       LIBRARIES pipenav_drivers pipenav_kernel)
pipenav_avr_test_image(pipenav-control-bench SOURCES control_bench_image.cpp
                       LIBRARIES pipenav_apps_robot pipenav_drivers pipenav_kernel)
pipenav_avr_test_image(pipenav-control-trace SOURCES control_trace_image.cpp
                       LIBRARIES pipenav_apps_robot pipenav_drivers pipenav_kernel)
pipenav_avr_test_image(pipenav-session-bench SOURCES session_bench_image.cpp
                       LIBRARIES pipenav_apps_session pipenav_kernel)
pipenav_avr_test_image(pipenav-navigator-bench SOURCES navigator_bench_image.cpp
                       LIBRARIES pipenav_apps_robot pipenav_apps_common pipenav_drivers
                                 pipenav_kernel)
