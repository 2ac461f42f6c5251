# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `kannala_brandt` camera model: cv::fisheye's equidistant k1..k4 model, valid beyond 90°.
avm_add_plugin(kannala_brandt SOURCES kannala_brandt_camera.cpp
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(kannala_brandt)
