# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The avm-slam command as a user runs it: exit codes, help, version, plugin listing.
find_package(nlohmann_json 3 REQUIRED)
avm_add_test(avm_cli_test SOURCES eval_perception_command_test.cpp main_test.cpp
                          plugins_command_test.cpp run_command_test.cpp simulate_command_test.cpp
             LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(avm_cli_test PRIVATE
  AVM_SLAM_EXE="$<TARGET_FILE:avm-slam>"
  AVM_TEST_PLUGIN_DIR="${AVM_TEST_PLUGIN_DIR}"
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(avm_cli_test avm-slam avm_test_plugins pinhole)
add_dependencies(avm_cli_test dataset)  # the dataset source plugin (simulate_command_test)

# `avm-slam optimize` (framework/app/optimize_command.cpp) on the g2o files of tests/data.
avm_add_test(avm_optimize_command_test SOURCES optimize_command_test.cpp
             LIBS nlohmann_json::nlohmann_json LABELS backend)
target_compile_definitions(avm_optimize_command_test PRIVATE AVM_SLAM_EXE="$<TARGET_FILE:avm-slam>")
add_dependencies(avm_optimize_command_test avm-slam)

# Tracking end to end on the ~150 m test drive (tests/data/sim/sim_tracking.yaml): the simulator,
# the perception plugins, the fusion modes and the matchers.
avm_add_test(avm_tracking_drive_test SOURCES tracking_drive_test.cpp
             LIBS avm_eval avm_io nlohmann_json::nlohmann_json
             LABELS integration TIMEOUT 1200)
target_compile_definitions(avm_tracking_drive_test PRIVATE
  AVM_SLAM_EXE="$<TARGET_FILE:avm-slam>"
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(avm_tracking_drive_test avm-slam garage_sim pinhole kannala_brandt mei specular
                 classical imu_wheel wheel imu
                 icp_line icp_point ordinary spq)

# Poses over DDS across processes (docs/dds.md): a run publishes, this test or `avm-slam echo`
# subscribes.
avm_add_test(avm_dds_run_test SOURCES dds_run_test.cpp
             LIBS avm_dds nlohmann_json::nlohmann_json LABELS dds integration TIMEOUT 900)
target_compile_definitions(avm_dds_run_test PRIVATE
  AVM_SLAM_EXE="$<TARGET_FILE:avm-slam>"
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
add_dependencies(avm_dds_run_test avm-slam garage_sim specular classical imu_wheel icp_line)
