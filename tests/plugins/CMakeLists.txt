# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# Test plugin libraries, in folders the loader tests point at (never the real plugin folder):
#   good/       well-behaved plugins (they pass the conformance suite)
#   stripped/   a good plugin after strip --strip-all
#   newer_minor/ a raw-ABI plugin whose table is of a newer minor (accepted)
#   broken/     each refused for one reason, beside two good ones
#   crashing/   crash inside dlopen; only the forked probe survives them
#   shadow/     a second library providing a name good/ already provides
set(AVM_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/plugins CACHE INTERNAL "")
set(_out ${AVM_TEST_PLUGIN_DIR})

function(avm_test_plugin name dir)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEFINES" ${ARGN})
  avm_add_plugin(${name} SOURCES ${ARG_SOURCES} OUTPUT_DIRECTORY ${_out}/${dir} NO_INSTALL)
  avm_set_warnings(${name})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
endfunction()

# avm_test_plugin_copy(<name> <dir> <of>): lib<name>.so in <dir>, a byte copy of target <of>
# (the same plugin found under another file name or folder), built without compiling again.
function(avm_test_plugin_copy name dir of)
  add_custom_command(OUTPUT ${_out}/${dir}/lib${name}.so
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_out}/${dir}
    COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${of}> ${_out}/${dir}/lib${name}.so
    DEPENDS ${of} VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${_out}/${dir}/lib${name}.so)
endfunction()

avm_test_plugin(test_pinhole good SOURCES test_camera.cpp)
avm_test_plugin(test_shifted_camera good SOURCES test_composite_camera.cpp)
avm_test_plugin(test_threshold_segmenter good SOURCES test_segmenter.cpp)
avm_test_plugin(test_newer_minor newer_minor SOURCES broken_plugin.cpp DEFINES NEWER_MINOR)

# A stripped copy (strip --strip-all): loads through the dynamic symbol table alone.
add_custom_command(OUTPUT ${_out}/stripped/libtest_stripped.so
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_out}/stripped
  COMMAND ${CMAKE_STRIP} --strip-all -o ${_out}/stripped/libtest_stripped.so
          $<TARGET_FILE:test_stripped_source>
  DEPENDS test_stripped_source VERBATIM)
avm_test_plugin(test_stripped_source stripped_src SOURCES test_camera.cpp
                DEFINES TEST_PLUGIN_NAME="test_stripped")
add_custom_target(test_stripped ALL DEPENDS ${_out}/stripped/libtest_stripped.so)

avm_test_plugin(test_dup_a broken SOURCES test_camera.cpp DEFINES TEST_PLUGIN_NAME="dup_camera")
avm_test_plugin_copy(test_dup_b broken test_dup_a)
avm_test_plugin(test_good_in_broken broken SOURCES test_camera.cpp
                DEFINES TEST_PLUGIN_NAME="survivor_camera")
avm_test_plugin(test_throwing_ctor broken SOURCES test_camera.cpp
                DEFINES TEST_PLUGIN_NAME="throwing_camera" TEST_CAMERA_THROWS)
foreach(_case ABI2_ONLY SMALL_TABLE UNKNOWN_FAMILY MISSING_QUERY)
  string(TOLOWER ${_case} _lower)
  avm_test_plugin(test_broken_${_lower} broken SOURCES broken_plugin.cpp DEFINES BROKEN_${_case})
endforeach()
# Unresolved symbol: built like a careless plugin, without -Wl,--no-undefined.
add_library(test_broken_unresolved MODULE broken_plugin.cpp)
target_link_libraries(test_broken_unresolved PRIVATE avm_sdk)
target_compile_definitions(test_broken_unresolved PRIVATE BROKEN_UNRESOLVED_SYMBOL)
set_target_properties(test_broken_unresolved PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_out}/broken)
# Not a shared object: a text file and an executable, both named *.so.
file(MAKE_DIRECTORY ${_out}/broken)
file(WRITE ${_out}/broken/libtext_file.so "this is not a shared object\n")

avm_test_plugin(test_static_segfault crashing SOURCES broken_plugin.cpp
                DEFINES BROKEN_STATIC_SEGFAULT)
avm_test_plugin(test_static_throw crashing SOURCES broken_plugin.cpp DEFINES BROKEN_STATIC_THROW)
avm_test_plugin_copy(test_survivor_crashing crashing test_good_in_broken)

avm_test_plugin_copy(test_shadow_pinhole shadow test_pinhole)

add_custom_target(avm_test_plugins DEPENDS
  test_pinhole test_shifted_camera test_threshold_segmenter test_newer_minor test_stripped
  test_dup_a test_dup_b test_good_in_broken test_throwing_ctor test_broken_abi2_only
  test_broken_small_table test_broken_unknown_family test_broken_missing_query
  test_broken_unresolved test_static_segfault test_static_throw test_survivor_crashing
  test_shadow_pinhole)

# runtime/: a synthetic sensor source and a dead-reckoning fusion mode (runtime tests).
avm_test_plugin(test_sensor_source runtime SOURCES test_sensor_source.cpp)
avm_test_plugin(test_fusion_mode runtime SOURCES test_fusion_mode.cpp)
add_dependencies(avm_test_plugins test_sensor_source test_fusion_mode)
