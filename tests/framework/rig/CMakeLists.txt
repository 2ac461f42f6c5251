# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_rig_test
  SOURCES bev_geometry_test.cpp bev_homography_test.cpp calibration_import_test.cpp rig_loader_test.cpp rig_pose_test.cpp rig_schema_test.cpp
          rig_test.cpp
  LIBS avm_rig)
# calibration_import_test creates the imported cameras with the in-tree camera-model plugins.
target_compile_definitions(avm_rig_test PRIVATE AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}")
foreach(_camera pinhole kannala_brandt mei)
  if(TARGET ${_camera})
    add_dependencies(avm_rig_test ${_camera})
  endif()
endforeach()
