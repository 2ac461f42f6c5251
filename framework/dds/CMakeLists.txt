# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_dds: publishing the run's outputs over Cyclone DDS (docs/dds.md), and subscribing to them
# (avm-slam echo, the tests). Plugins never link it.
find_package(CycloneDDS REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)

# The ROS 2 message types of sdk/idl/, compiled once (DESIGN.md §7: idlc_generate's INTERFACE
# library would compile the generated C into every target that links it).
set(AVM_IDL_FILES
    ${PROJECT_SOURCE_DIR}/sdk/idl/builtin_interfaces.idl
    ${PROJECT_SOURCE_DIR}/sdk/idl/std_msgs.idl
    ${PROJECT_SOURCE_DIR}/sdk/idl/geometry_msgs.idl
    ${PROJECT_SOURCE_DIR}/sdk/idl/nav_msgs.idl
    ${PROJECT_SOURCE_DIR}/sdk/idl/tf2_msgs.idl
    ${PROJECT_SOURCE_DIR}/sdk/idl/sensor_msgs.idl
    ${PROJECT_SOURCE_DIR}/sdk/idl/avm_slam_msgs.idl)
idlc_generate(TARGET avm_dds_idl FILES ${AVM_IDL_FILES} DEFAULT_EXTENSIBILITY final
              INCLUDES ${PROJECT_SOURCE_DIR}/sdk/idl)
add_library(avm_dds_types STATIC types.c)
set_target_properties(avm_dds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)
# PRIVATE: the generated sources compile here only; the generated headers are public.
target_link_libraries(avm_dds_types PRIVATE avm_dds_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(avm_dds_types PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

add_library(avm_dds STATIC domain.cpp messages.cpp publisher.cpp subscriber.cpp)
avm_set_warnings(avm_dds)
target_include_directories(avm_dds PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_dds PUBLIC avm_dds_types avm_config CycloneDDS::ddsc Eigen3::Eigen
                      PRIVATE spdlog::spdlog)
