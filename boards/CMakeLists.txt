# boards/CMakeLists.txt — one library per board: pin map, clock, initialisation.
# SPDX-License-Identifier: Apache-2.0
if(PIPENAV_TARGET STREQUAL "robot")
  set(board_dirs robot_mega2560)
elseif(PIPENAV_TARGET STREQUAL "robot_hil")
  set(board_dirs robot_mega2560_hil)
elseif(PIPENAV_TARGET STREQUAL "relay")
  set(board_dirs relay_mega2560)
else()
  set(board_dirs native)
endif()
foreach(board IN LISTS board_dirs)
  pipenav_firmware_library(pipenav_board_${board} SOURCES ${board}/board.cpp
                           LIBRARIES pipenav_kernel pipenav_drivers pipenav_link)
  target_include_directories(pipenav_board_${board} PUBLIC ${board})
endforeach()
if(NOT PIPENAV_AVR)
  # The native board's devices are the host fakes, fed through its link to a rig.
  target_sources(pipenav_board_native PRIVATE native/link.cpp native/link_transport.cpp)
  target_link_libraries(pipenav_board_native PUBLIC pipenav_drivers_host)
endif()
