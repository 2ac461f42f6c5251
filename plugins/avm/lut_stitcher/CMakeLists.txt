# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `lut_stitcher` stitcher: fisheye images -> BEV through a lookup table computed once
# (configuration (a) homographies or (b) extrinsics; DESIGN.md §1). avm_lut_stitcher_core is
# the algorithm, position-independent so the plugin links it; tests and the benchmark link it
# too. It sees only sdk/ and third-party libraries, like every plugin.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
add_library(avm_lut_stitcher_core STATIC
            camera_map.cpp gain_compensation.cpp homography_file.cpp lut_stitcher.cpp
            region_assignment.cpp span_sampler.cpp stitch_table.cpp)
set_target_properties(avm_lut_stitcher_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(avm_lut_stitcher_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_lut_stitcher_core PUBLIC avm_sdk Eigen3::Eigen opencv_core
                      opencv_imgproc opencv_imgcodecs yaml-cpp Threads::Threads)
avm_set_warnings(avm_lut_stitcher_core)
avm_add_plugin(lut_stitcher SOURCES lut_stitcher_plugin.cpp LIBS avm_lut_stitcher_core
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(lut_stitcher)
