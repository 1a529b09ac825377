# hil/simavr/CMakeLists.txt — pipenav-simavr, the simavr runner (GPL-3.0-or-later, links libsimavr).
# SPDX-License-Identifier: GPL-3.0-or-later
find_library(SIMAVR_LIBRARY simavr REQUIRED)
find_library(SIMAVR_PARTS_LIBRARY simavrparts REQUIRED)
find_library(ELF_LIBRARY elf REQUIRED)
find_package(Threads REQUIRED)
add_executable(pipenav-simavr pipenav_simavr.cpp mpu6050_model.cpp)
target_compile_features(pipenav-simavr PRIVATE cxx_std_17)
target_link_libraries(pipenav-simavr PRIVATE pipenav_warnings)
# uart_pty.h includes simavr headers without their folder.
target_include_directories(pipenav-simavr SYSTEM PRIVATE /usr/include/simavr)
# The link's frame table (Apache-2.0): the TickAck id that ends the firmware's turn.
target_include_directories(pipenav-simavr PRIVATE ${CMAKE_SOURCE_DIR}/drivers/link/include)
# The MPU-6050 model is pipenav's host fake chip (Apache-2.0, which GPLv3 code may link).
target_link_libraries(pipenav-simavr PRIVATE pipenav_drivers_host ${SIMAVR_PARTS_LIBRARY} ${SIMAVR_LIBRARY}
                      ${ELF_LIBRARY} Threads::Threads util)
