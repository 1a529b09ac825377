# tests/unit/hil/python/CMakeLists.txt — pytest suites of the pipenav_hil Python module (world
# model and frame codec), run with Debian's /usr/bin/python3 against the module of this build.
# SPDX-License-Identifier: Apache-2.0
set(python_test_environment
  "PYTHONPATH=$<TARGET_FILE_DIR:pipenav_hil>;PIPENAV_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  # The asan preset: the interpreter is not instrumented, so the ASan runtime must be loaded
  # before anything else (LD_PRELOAD); CPython's own allocations at exit are not leaks of ours.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                  OUTPUT_VARIABLE ubsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND python_test_environment "LD_PRELOAD=${asan_runtime}:${ubsan_runtime}"
       "ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME hil_python_bindings
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(hil_python_bindings PROPERTIES
  ENVIRONMENT "${python_test_environment}"
  TIMEOUT 300)
