# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The garage simulator's engine: one test executable per <name>_test.cpp, each linking
# avm_garage_sim_core (tests may see a plugin's internals; the kernel never does) and the
# plugin registry, to create camera models the way the plugin does.
if(NOT TARGET avm_garage_sim_core)
  return()
endif()
file(GLOB _sim_tests CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(SORT _sim_tests)
foreach(_test IN LISTS _sim_tests)
  get_filename_component(_name ${_test} NAME_WE)
  avm_add_test(garage_sim_${_name} SOURCES ${_test} LIBS avm_garage_sim_core avm_plugin
               TIMEOUT 600)
  target_compile_definitions(garage_sim_${_name} PRIVATE
    AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(garage_sim_${_name} kannala_brandt garage_sim)
endforeach()
# The dataset test runs `avm-slam simulate`.
target_compile_definitions(garage_sim_garage_sim_dataset_test PRIVATE
  AVM_SLAM_EXE="$<TARGET_FILE:avm-slam>")
add_dependencies(garage_sim_garage_sim_dataset_test avm-slam dataset)
