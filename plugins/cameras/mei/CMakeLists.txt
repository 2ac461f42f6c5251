# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `mei` camera model: the unified omnidirectional model (Mei & Rives) in CamOdoCal's
# convention (xi; k1, k2, p1, p2; gamma1, gamma2, u0, v0).
avm_add_plugin(mei SOURCES mei_camera.cpp
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(mei)
