# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The fusion modes (plugins/fusion/): fusion_modes_test drives avm_fusion_core on synthetic
# samples and creates the three plugins through the build tree's registry; fusion_consistency_test
# is the Monte-Carlo NEES figure on the garage simulator's IMU and wheel streams (tests may link
# avm_garage_sim_core; the plugins do not).
if(NOT TARGET avm_fusion_core OR NOT TARGET avm_garage_sim_core)
  return()
endif()
avm_add_test(fusion_consistency_test SOURCES fusion_consistency_test.cpp
             LIBS avm_fusion_core avm_garage_sim_core TIMEOUT 300)
avm_add_test(fusion_modes_test SOURCES fusion_modes_test.cpp
             LIBS avm_fusion_core avm_garage_sim_core avm_plugin)
target_compile_definitions(fusion_modes_test PRIVATE
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(fusion_modes_test wheel imu imu_wheel)
