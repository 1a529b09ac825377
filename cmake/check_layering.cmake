# cmake/check_layering.cmake — the include rules of the layers (ARCHITECTURE.md, "Layers"), run as
# a test: cmake -DSOURCE_DIR=... -P check_layering.cmake. Fails naming each offending line.
# SPDX-License-Identifier: Apache-2.0
# - Firmware (kernel, drivers, apps, boards) never includes hil/.
# - The link library (drivers/link) is reached only through its own include root
#   ("link/codec.hpp"), never by a path from the source root, so only a target that links
#   pipenav_link can include it.
# - The link library itself includes nothing of the project but its own headers.
set(problems "")
file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR}
     ${SOURCE_DIR}/kernel/*.?pp ${SOURCE_DIR}/drivers/*.?pp ${SOURCE_DIR}/apps/*.?pp
     ${SOURCE_DIR}/boards/*.?pp ${SOURCE_DIR}/hil/*.?pp ${SOURCE_DIR}/tests/*.?pp)
foreach(source IN LISTS sources)
  file(STRINGS ${SOURCE_DIR}/${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]*)\".*" "\\1" path "${line}")
    if(source MATCHES "^(kernel|drivers|apps|boards)/" AND path MATCHES "^hil/")
      list(APPEND problems "${source}: firmware includes the rig: ${path}")
    endif()
    if(path MATCHES "^(drivers/link/|hil/protocol/.*\\.hpp)")
      list(APPEND problems "${source}: ${path}: include the link library as \"link/...\"")
    endif()
    if(source MATCHES "^drivers/link/" AND NOT path MATCHES "^link/")
      list(APPEND problems "${source}: the link library includes ${path}")
    endif()
  endforeach()
endforeach()
if(problems)
  list(JOIN problems "\n" text)
  message(FATAL_ERROR "layering broken:\n${text}")
endif()
list(LENGTH sources count)
message(STATUS "layering: ${count} files checked")
