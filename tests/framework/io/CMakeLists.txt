# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_io_tum_trajectory_test SOURCES tum_trajectory_test.cpp LIBS avm_io LABELS io)
avm_add_test(avm_io_run_directory_test SOURCES run_directory_test.cpp LIBS avm_io LABELS io)
