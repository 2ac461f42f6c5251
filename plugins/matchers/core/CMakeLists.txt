# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The semantic ICP matchers' shared core: avm_matcher_core holds the algorithm (semantic_icp.h,
# semantic_target.h, match_score.h) and the plugins' shared body (icp_matcher_plugin.h),
# position-independent and hidden so that both plugin libraries link it and tests and the
# benchmark call it directly. nanoflann (Debian's libnanoflann-dev) is header-only.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(AVM_NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
add_library(avm_matcher_core STATIC icp_options.cpp semantic_target.cpp match_score.cpp
            semantic_icp.cpp icp_matcher_plugin.cpp)
set_target_properties(avm_matcher_core PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(avm_matcher_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(avm_matcher_core SYSTEM PRIVATE ${AVM_NANOFLANN_INCLUDE_DIR})
target_link_libraries(avm_matcher_core PUBLIC avm_sdk Eigen3::Eigen)
avm_set_warnings(avm_matcher_core)
