# hil/lqr/CMakeLists.txt — pipenav_lqr (linear tilt model, ZOH, our DARE solver) and
# pipenav-lqr-design, the host tool that writes apps/robot/lqr_gains.hpp.
# SPDX-License-Identifier: Apache-2.0
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(pipenav_lqr STATIC lqr.cpp tilt_model.cpp design_output.cpp)
target_compile_features(pipenav_lqr PUBLIC cxx_std_17)
target_link_libraries(pipenav_lqr PRIVATE pipenav_warnings)
target_include_directories(pipenav_lqr PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pipenav_lqr PUBLIC pipenav_world Eigen3::Eigen)

add_executable(pipenav-lqr-design lqr_design.cpp)
target_compile_features(pipenav-lqr-design PRIVATE cxx_std_17)
target_link_libraries(pipenav-lqr-design PRIVATE pipenav_warnings)
target_compile_definitions(pipenav-lqr-design PRIVATE PIPENAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(pipenav-lqr-design PRIVATE pipenav_lqr)
