# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_dds_test SOURCES messages_test.cpp loopback_test.cpp wire_test.cpp LIBS avm_dds
             LABELS dds)
