# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_backend: the pose-graph core on Ceres (docs/pose-graph.md): SE(2)/SE(3) graphs, g2o I/O,
# odometry and chordal initialization, SE-Sync's objective. Headers are included as
# "framework/backend/<name>.h". Ceres' autodiff is confined to pose_graph_2d.cpp and
# pose_graph_3d.cpp.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)

add_library(avm_backend STATIC
  ceres_solve.cpp
  chordal_initialization.cpp
  g2o_io.cpp
  odometry_initialization.cpp
  pose_graph_2d.cpp
  pose_graph_3d.cpp
  se_sync_objective.cpp
  solve_options.cpp)
target_include_directories(avm_backend PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(avm_backend PUBLIC Eigen3::Eigen PRIVATE Ceres::ceres)
target_compile_features(avm_backend PUBLIC cxx_std_17)
avm_set_warnings(avm_backend)
