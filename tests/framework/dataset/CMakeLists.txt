# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
avm_add_test(avm_dataset_test
  SOURCES dataset_writer_test.cpp dataset_recorder_test.cpp preview_strip_test.cpp
          size_estimate_test.cpp
  LIBS avm_dataset opencv_core opencv_imgcodecs LABELS dataset)
