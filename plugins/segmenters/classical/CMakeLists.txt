# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `classical` segmenter: avm_seg_classical_core is the algorithm (paint mask, components,
# rules), position-independent so the plugin links it and tests and benchmarks call it directly.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
add_library(avm_seg_classical_core STATIC classical_options.cpp paint_mask.cpp
            component_features.cpp component_classifier.cpp classical_segmenter.cpp)
set_target_properties(avm_seg_classical_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(avm_seg_classical_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_seg_classical_core PUBLIC opencv_core opencv_imgproc)
avm_set_warnings(avm_seg_classical_core)
avm_add_plugin(classical SOURCES classical_segmenter_plugin.cpp LIBS avm_seg_classical_core
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(classical)
