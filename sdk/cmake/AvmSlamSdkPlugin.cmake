# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
#
# avm_add_plugin(<name> SOURCES <src>... [LIBS <lib>...]
#                [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>] [NO_INSTALL])
#
# Builds one avm-slam plugin: a shared object lib<name>.so, linked against AvmSlamSdk::sdk,
# with hidden visibility (only the query symbol is exported) and -Wl,--no-undefined (every
# symbol resolved at link time, so a missing one fails the build, not the load).
#   OUTPUT_DIRECTORY     where the .so is written (default: ${CMAKE_BINARY_DIR}/plugins)
#   INSTALL_DESTINATION  where `cmake --install` puts it (default: lib/avm-slam/plugins)
# Point avm-slam at the output with --plugin-dir or AVM_PLUGIN_PATH.
include_guard(GLOBAL)
function(avm_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES;LIBS"
                        ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "avm_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  endif()
  if(NOT ARG_INSTALL_DESTINATION)
    set(ARG_INSTALL_DESTINATION lib/avm-slam/plugins)
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE AvmSlamSdk::sdk ${ARG_LIBS})
  set(_build_type "${CMAKE_BUILD_TYPE}")
  if(NOT _build_type)
    set(_build_type "none")
  endif()
  target_compile_definitions(${name} PRIVATE AVM_PLUGIN_BUILD_TYPE="${_build_type}")
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden
    C_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  target_link_options(${name} PRIVATE -Wl,--no-undefined)
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION ${ARG_INSTALL_DESTINATION})
  endif()
endfunction()
