# tests/fuzz/CMakeLists.txt — fuzz targets (docs/fuzzing.md). In the fuzz preset (clang 14,
# PIPENAV_FUZZ=ON) each is a libFuzzer binary fuzz_NAME; in every other host build the same
# source is linked with replay_main.cpp as fuzz_NAME_replay and ctest runs it on the seed corpus
# (corpus/NAME) and the regression inputs of found crashes (regressions/NAME).
# SPDX-License-Identifier: Apache-2.0
set(PIPENAV_FUZZ_TARGETS frame_codec console cc1200_rx scenario radio_session)
set(fuzz_libs_frame_codec pipenav_link)
set(fuzz_libs_console pipenav_apps_robot)
set(fuzz_libs_cc1200_rx pipenav_drivers_host)
set(fuzz_libs_scenario pipenav_world)
set(fuzz_libs_radio_session pipenav_apps_relay pipenav_apps_session pipenav_apps_common)

foreach(name ${PIPENAV_FUZZ_TARGETS})
  if(PIPENAV_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_${name}_replay)
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME ${target}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  target_compile_features(${target} PRIVATE cxx_std_17)
  target_link_libraries(${target} PRIVATE pipenav_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${fuzz_libs_${name}})
  list(APPEND fuzz_binaries ${target})
endforeach()
if(PIPENAV_FUZZ)
  add_custom_target(fuzzers DEPENDS ${fuzz_binaries})
endif()
