# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `pinhole` camera model: OpenCV's radial-tangential (k1, k2, p1, p2, k3) pinhole camera.
avm_add_plugin(pinhole SOURCES pinhole_camera.cpp
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(pinhole)
