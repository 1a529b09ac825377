# apps/CMakeLists.txt — pure application logic (no registers) and the per-app composition roots.
# SPDX-License-Identifier: Apache-2.0
pipenav_firmware_library(pipenav_apps_common
  SOURCES common/text_buffer.cpp common/console.cpp common/status_report.cpp
          common/console_service.cpp common/line_reader.cpp
  LIBRARIES pipenav_kernel)

# The radio session (robot and relay node, docs/radio-session.md) and the relay node's logic
# (docs/relay.md): pure, no board.
pipenav_firmware_library(pipenav_apps_session
  SOURCES session/speck_cmac.cpp session/wire.cpp session/command_auth.cpp
          session/robot_session.cpp session/boot_counter.cpp
  LIBRARIES pipenav_kernel)

pipenav_firmware_library(pipenav_apps_relay
  SOURCES relay/relay_node.cpp relay/relay_config.cpp relay/relay_console.cpp relay/uplink.cpp
  LIBRARIES pipenav_apps_session pipenav_apps_common)

pipenav_firmware_library(pipenav_apps_robot SOURCES robot/sensor_fit.cpp robot/motion_command_frame.cpp
                         robot/control/attitude_observer.cpp robot/control/wheel_pid.cpp
                         robot/control/stabiliser.cpp robot/control/motion_controller.cpp
                         robot/control/health_monitor.cpp robot/motion_console.cpp
                         robot/mission_map.cpp robot/stop_estimator.cpp robot/navigator.cpp
                         robot/sampler.cpp robot/radio_adapters.cpp
                         LIBRARIES pipenav_drivers pipenav_apps_common pipenav_link
                                   pipenav_apps_session)

if(PIPENAV_TARGET STREQUAL "robot")
  pipenav_avr_image(pipenav-robot SOURCES robot/main.cpp robot/app.cpp
                    LIBRARIES pipenav_board_robot_mega2560 pipenav_apps_common pipenav_apps_robot
                              pipenav_apps_session)
elseif(PIPENAV_TARGET STREQUAL "robot_hil")
  # The HIL image: the same robot app over the link-fed board (boards/robot_mega2560_hil).
  pipenav_avr_image(pipenav-robot-hil SOURCES robot/main.cpp robot/app.cpp
                    LIBRARIES pipenav_board_robot_mega2560_hil pipenav_apps_common
                              pipenav_apps_robot pipenav_apps_session)
elseif(PIPENAV_TARGET STREQUAL "relay")
  pipenav_avr_image(pipenav-relay SOURCES relay/main.cpp relay/app.cpp
                    LIBRARIES pipenav_board_relay_mega2560 pipenav_apps_common pipenav_apps_relay)
elseif(PIPENAV_TARGET STREQUAL "native")
  foreach(app robot relay)
    add_executable(pipenav-${app}-native ${app}/main.cpp ${app}/app.cpp)
    target_link_libraries(pipenav-${app}-native PRIVATE pipenav_board_native pipenav_apps_common
                          pipenav_firmware_options)
  endforeach()
  target_link_libraries(pipenav-robot-native PRIVATE pipenav_apps_robot pipenav_apps_session)
  target_link_libraries(pipenav-relay-native PRIVATE pipenav_apps_relay)
endif()
