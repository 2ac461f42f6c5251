# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_plugin: discovery, loading (Boost.DLL), the forked load probe, instances, host services.
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(spdlog REQUIRED)
add_library(avm_plugin STATIC
  elf_check.cpp
  instance_host.cpp
  load_probe.cpp
  plugin_instance.cpp
  plugin_library.cpp
  plugin_registry.cpp)
avm_set_warnings(avm_plugin)
target_include_directories(avm_plugin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_plugin PUBLIC avm_sdk PRIVATE Boost::filesystem spdlog::spdlog ${CMAKE_DL_LIBS})
target_compile_definitions(avm_plugin PRIVATE
  AVM_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}"
  AVM_PLUGIN_RELDIR="${AVM_PLUGIN_INSTALL_DIR}")
