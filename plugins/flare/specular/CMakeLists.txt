# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The `specular` flare remover. avm_flare_specular_core is the algorithm (specular_layer.h),
# position-independent so that the plugin links it and tests and benchmarks call it directly;
# like every plugin it sees only sdk/ and third-party libraries.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
add_library(avm_flare_specular_core STATIC specular_layer.cpp)
set_target_properties(avm_flare_specular_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(avm_flare_specular_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_flare_specular_core PUBLIC opencv_core opencv_imgproc)
avm_set_warnings(avm_flare_specular_core)

avm_add_plugin(specular SOURCES specular_plugin.cpp LIBS avm_flare_specular_core
               OUTPUT_DIRECTORY ${AVM_PLUGIN_OUTPUT_DIR}
               INSTALL_DESTINATION ${AVM_PLUGIN_INSTALL_DIR})
avm_set_warnings(specular)
