# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_dataset: writing a dataset folder (docs/dataset.md) from the runtime's sensor events, the
# preview strip and the size estimate of `avm-slam simulate`. It sits above avm_runtime (it
# consumes runtime::SensorEvent) and avm_io (TUM lines), which is why it is not part of avm_io:
# avm_runtime already links avm_io.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(avm_dataset STATIC
  dataset_recorder.cpp
  dataset_writer.cpp
  output_folder.cpp
  preview_strip.cpp
  size_estimate.cpp)
avm_set_warnings(avm_dataset)
target_include_directories(avm_dataset PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_dataset PUBLIC avm_runtime avm_io avm_sdk
                      PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
