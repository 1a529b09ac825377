# tests/CMakeLists.txt — host unit tests (GoogleTest/GoogleMock), mirroring the source tree.
# SPDX-License-Identifier: Apache-2.0
add_subdirectory(unit/kernel)
add_subdirectory(unit/apps)
add_subdirectory(unit/apps/robot)
add_subdirectory(unit/hil)
add_subdirectory(unit/hil/sim)
add_subdirectory(unit/hil/sil)
add_subdirectory(unit/hil/lqr)
add_subdirectory(unit/hil/python)
add_subdirectory(unit/drivers)
add_subdirectory(target/host)
add_subdirectory(fuzz)

# Layout check: every C++ file as .clang-format (STYLE.md) lays it out.
find_program(CLANG_FORMAT clang-format REQUIRED)
file(GLOB_RECURSE formatted_sources CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/kernel/*.[ch]pp ${CMAKE_SOURCE_DIR}/drivers/*.[ch]pp
  ${CMAKE_SOURCE_DIR}/apps/*.[ch]pp ${CMAKE_SOURCE_DIR}/boards/*.[ch]pp
  ${CMAKE_SOURCE_DIR}/hil/*.[ch]pp ${CMAKE_SOURCE_DIR}/tests/*.[ch]pp)
add_test(NAME clang_format_layout
         COMMAND ${CLANG_FORMAT} --dry-run --Werror ${formatted_sources})
