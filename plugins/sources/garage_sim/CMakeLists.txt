# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The garage simulator: sim/ is its engine (world, drive, sensors, renderer) as a static
# library that the `garage_sim` source plugin and the simulator's tests link.
add_subdirectory(sim)
avm_add_plugin(garage_sim SOURCES garage_sim_source.cpp LIBS avm_garage_sim_core
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(garage_sim)
