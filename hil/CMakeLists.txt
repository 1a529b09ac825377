# hil/CMakeLists.txt — host tools of the HIL rig.
# SPDX-License-Identifier: Apache-2.0
add_subdirectory(protocol)
add_subdirectory(simavr)
add_subdirectory(sim)
add_subdirectory(lqr)
add_subdirectory(sil)
add_subdirectory(python)
