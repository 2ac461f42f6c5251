# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `wheel` fusion mode: a thin plugin over avm_fusion_core (plugins/fusion/core).
avm_add_plugin(wheel SOURCES wheel_plugin.cpp LIBS avm_fusion_core
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(wheel)
