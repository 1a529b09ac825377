# hil/protocol/CMakeLists.txt — the .dbc generator over the frame table of the firmware's link
# library (drivers/link, pipenav_link).
# SPDX-License-Identifier: Apache-2.0

add_executable(pipenav-dbc-gen dbc_gen.cpp)
target_compile_features(pipenav-dbc-gen PRIVATE cxx_std_17)
target_link_libraries(pipenav-dbc-gen PRIVATE pipenav_warnings pipenav_link)

# The .dbc of this build: build/host/hil/protocol/pipenav_hil.dbc (not committed).
set(PIPENAV_HIL_DBC ${CMAKE_CURRENT_BINARY_DIR}/pipenav_hil.dbc CACHE INTERNAL "generated .dbc")
add_custom_command(OUTPUT ${PIPENAV_HIL_DBC}
  COMMAND pipenav-dbc-gen ${PIPENAV_HIL_DBC}
  DEPENDS pipenav-dbc-gen
  COMMENT "Generating pipenav_hil.dbc from drivers/link/include/link/frames.hpp"
  VERBATIM)
add_custom_target(pipenav_hil_dbc ALL DEPENDS ${PIPENAV_HIL_DBC})
