# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_garage_sim_core: the simulator's engine, position-independent so that the plugin (a
# shared object) can link it. Sees only sdk/ and third-party libraries, like every plugin.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
file(GLOB _sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT _sim_sources)
if(NOT _sim_sources)
  return()
endif()
add_library(avm_garage_sim_core STATIC ${_sim_sources})
set_target_properties(avm_garage_sim_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(avm_garage_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_garage_sim_core PUBLIC avm_sdk Eigen3::Eigen ${OpenCV_LIBS} yaml-cpp
                      Threads::Threads)
avm_set_warnings(avm_garage_sim_core)
