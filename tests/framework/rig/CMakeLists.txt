# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
avm_add_test(avm_rig_test
  SOURCES bev_geometry_test.cpp rig_loader_test.cpp rig_pose_test.cpp rig_schema_test.cpp
          rig_test.cpp
  LIBS avm_rig)
