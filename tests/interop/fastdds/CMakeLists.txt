# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# A second DDS implementation receives the poses avm-slam publishes: a subscriber built with
# eProsima Fast DDS (Debian's libfastrtps-dev and fastddsgen) from the same IDL.
find_package(fastrtps QUIET)
find_program(FASTDDSGEN fastddsgen)
set(_missing)
if(NOT fastrtps_FOUND)
  list(APPEND _missing "Fast DDS (libfastrtps-dev)")
endif()
if(NOT FASTDDSGEN)
  list(APPEND _missing "fastddsgen")
endif()
if(_missing)
  list(JOIN _missing " and " _missing)
  message(STATUS "Fast DDS interop test skipped: ${_missing} not found "
                 "(scripts/install-deps installs both)")
  return()
endif()

# fastddsgen follows the #includes: geometry_msgs.idl alone yields the C++ of std_msgs.idl and
# builtin_interfaces.idl too, each as <name>.h/.cxx (the types) and <name>PubSubTypes.h/.cxx
# (their serialization for Fast DDS).
set(_idl_dir ${PROJECT_SOURCE_DIR}/sdk/idl)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/idl)
set(_gen_sources)
set(_gen_headers)
foreach(_name builtin_interfaces std_msgs geometry_msgs)
  list(APPEND _gen_sources ${_gen_dir}/${_name}.cxx ${_gen_dir}/${_name}PubSubTypes.cxx)
  list(APPEND _gen_headers ${_gen_dir}/${_name}.h ${_gen_dir}/${_name}PubSubTypes.h)
endforeach()
add_custom_command(
  OUTPUT ${_gen_sources} ${_gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
  COMMAND ${FASTDDSGEN} -replace -I ${_idl_dir} -d ${_gen_dir} ${_idl_dir}/geometry_msgs.idl
  DEPENDS ${_idl_dir}/builtin_interfaces.idl ${_idl_dir}/std_msgs.idl
          ${_idl_dir}/geometry_msgs.idl
  COMMENT "fastddsgen: C++ for Fast DDS from sdk/idl/geometry_msgs.idl"
  VERBATIM)
# Generated code: without the project's warnings, its headers included as system headers.
add_library(avm_fastdds_types STATIC ${_gen_sources})
target_include_directories(avm_fastdds_types SYSTEM PUBLIC ${_gen_dir})
target_link_libraries(avm_fastdds_types PUBLIC fastrtps)

add_executable(avm_fastdds_pose_subscriber fastdds_pose_subscriber.cpp)
avm_set_warnings(avm_fastdds_pose_subscriber)
target_link_libraries(avm_fastdds_pose_subscriber PRIVATE avm_fastdds_types)
# Beside the test executables, not in bin/ with the programs a user runs.
set_target_properties(avm_fastdds_pose_subscriber PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

avm_add_test(avm_fastdds_interop_test SOURCES fastdds_interop_test.cpp
             LABELS dds integration TIMEOUT 360)
target_compile_definitions(avm_fastdds_interop_test PRIVATE
  AVM_SLAM_EXE="$<TARGET_FILE:avm-slam>"
  AVM_PLUGIN_OUTPUT_DIR="${AVM_PLUGIN_OUTPUT_DIR}"
  AVM_FASTDDS_POSE_SUBSCRIBER="$<TARGET_FILE:avm_fastdds_pose_subscriber>")
# The run of tests/data/sim/sim_tracking.yaml, as in avm_dds_run_test.
add_dependencies(avm_fastdds_interop_test avm-slam avm_fastdds_pose_subscriber
                 garage_sim specular classical imu_wheel icp_line)
