# hil/python/CMakeLists.txt — pipenav_hil, the Python module (pybind11) of the world model and the
# HIL frame codec, for the python-can rig. Built for Debian's /usr/bin/python3.
# SPDX-License-Identifier: Apache-2.0

# FindPython (not the PATH's python3, which may be another interpreter): the module's ABI tag
# and headers must be those of Debian's python3 that the rig and the tests run.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the pipenav_hil module is built for")
find_package(Python REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

# rig_session.cpp reuses the SIL runner's world link, advertiser, relay nodes and metrics
# (hil/sil, pipenav_sil_core) so a HIL run's world side is the SIL's.
# NO_EXTRAS: no link-time optimisation or stripping; the module is one translation unit over two
# ordinary static libraries, so LTO would only lengthen the link.
pybind11_add_module(pipenav_hil NO_EXTRAS bindings.cpp rig_session.cpp)
target_compile_features(pipenav_hil PRIVATE cxx_std_17)
target_link_libraries(pipenav_hil PRIVATE pipenav_warnings)
target_include_directories(pipenav_hil PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(pipenav_hil PRIVATE pipenav_sil_core)
