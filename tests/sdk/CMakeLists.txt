# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_sdk_test SOURCES params_test.cpp status_test.cpp register_test.cpp rig_test.cpp
             LIBS avm_sdk)
# Out of tree: install to a temporary prefix, build sdk/examples against it, load it.
add_test(NAME sdk_out_of_tree_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:avm_conformance_test>)
set_tests_properties(sdk_out_of_tree_plugin PROPERTIES TIMEOUT 300 LABELS integration)
# Out of tree: the DDS subscriber examples against the installed SDK, receiving a run's poses.
add_test(NAME sdk_out_of_tree_subscribers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_subscribers_test.sh
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} 215)
set_tests_properties(sdk_out_of_tree_subscribers PROPERTIES TIMEOUT 600 LABELS "integration;dds")
