# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
foreach(name IN ITEMS pose_graph_2d pose_graph_3d g2o_io initialization se_sync_objective)
  avm_add_test(avm_backend_${name}_test SOURCES ${name}_test.cpp LIBS avm_backend
               LABELS backend)
endforeach()

# The public benchmark graphs against the committed scipy reference values and SE-Sync's
# published optima; sphere2500 makes it the slowest backend test (about 25 s in Release).
avm_add_test(avm_backend_benchmark_graphs_test SOURCES benchmark_graphs_test.cpp
             LIBS avm_backend LABELS backend TIMEOUT 300)
