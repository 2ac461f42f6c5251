# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# The SDK: header-only C ABI + C++ plugin base classes, installable on its own as the CMake
# package AvmSlamSdk (find_package(AvmSlamSdk); avm_add_plugin(name SOURCES ...)), and the IDL
# of the DDS messages avm-slam publishes (AvmSlamSdk_IDL_DIR; docs/dds.md).
configure_file(include/avm/sdk/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/avm/sdk/version.h @ONLY)

add_library(avm_sdk INTERFACE)
add_library(AvmSlamSdk::sdk ALIAS avm_sdk)
set_target_properties(avm_sdk PROPERTIES EXPORT_NAME sdk)
target_compile_features(avm_sdk INTERFACE cxx_std_17)
target_include_directories(avm_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

include(cmake/AvmSlamSdkPlugin.cmake)

set(AVM_SDK_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/AvmSlamSdk)
install(TARGETS avm_sdk EXPORT AvmSlamSdkTargets)
install(DIRECTORY include/avm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/avm/sdk/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/avm/sdk)
install(EXPORT AvmSlamSdkTargets NAMESPACE AvmSlamSdk:: DESTINATION ${AVM_SDK_CMAKE_DIR})

set(AVM_SDK_IDL_DIR ${CMAKE_INSTALL_DATADIR}/avm-slam/idl)
install(DIRECTORY idl/ DESTINATION ${AVM_SDK_IDL_DIR})

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/AvmSlamSdkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/AvmSlamSdkConfig.cmake INSTALL_DESTINATION ${AVM_SDK_CMAKE_DIR}
  PATH_VARS AVM_SDK_IDL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/AvmSlamSdkConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/AvmSlamSdkConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/AvmSlamSdkConfigVersion.cmake
              cmake/AvmSlamSdkPlugin.cmake
        DESTINATION ${AVM_SDK_CMAKE_DIR})
