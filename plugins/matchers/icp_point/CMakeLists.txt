# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `icp_point` matcher: semantic ICP, point-to-point variant (plugins/matchers/core).
avm_add_plugin(icp_point SOURCES icp_point_plugin.cpp LIBS avm_matcher_core
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(icp_point)
