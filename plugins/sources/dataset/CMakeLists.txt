# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `dataset` source plugin: reads a dataset folder (docs/dataset.md) back as sensor events.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
find_package(yaml-cpp REQUIRED)
avm_add_plugin(dataset SOURCES csv_file.cpp dataset_manifest.cpp dataset_source.cpp png_image.cpp
               LIBS opencv_core opencv_imgcodecs yaml-cpp
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
target_include_directories(dataset PRIVATE ${PROJECT_SOURCE_DIR})
avm_set_warnings(dataset)
