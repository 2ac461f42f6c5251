# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_config: the run configuration (schema, validation with file:line:col messages, --set
# overrides, --print-config) and the YAML machinery the rig loader shares; configs/default.yaml
# and configs/rigs/*.yaml are embedded in it.
find_package(yaml-cpp REQUIRED)

set(_embedded configs/default.yaml)
file(GLOB _rigs RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/configs/rigs/*.yaml)
list(SORT _rigs)
list(APPEND _embedded ${_rigs})
set(_embedded_paths "")
foreach(_file IN LISTS _embedded)
  list(APPEND _embedded_paths ${PROJECT_SOURCE_DIR}/${_file})
endforeach()
string(REPLACE ";" "|" _embedded_arg "${_embedded}")
set(_embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_configs.cpp)
add_custom_command(OUTPUT ${_embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DFILES=${_embedded_arg}
          -DOUTPUT=${_embedded_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${_embedded_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding configs/ into avm_config" VERBATIM)

add_library(avm_config STATIC
  config.cpp
  config_loader.cpp
  config_schema.cpp
  dds_names.cpp
  document.cpp
  document_emitter.cpp
  effective_access.cpp
  nearest_name.cpp
  override.cpp
  param_conversion.cpp
  problem.cpp
  registry_plugin_schemas.cpp
  scalar_syntax.cpp
  schema.cpp
  source_file.cpp
  validator.cpp
  ${_embedded_cpp})
avm_set_warnings(avm_config)
target_include_directories(avm_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(avm_config PUBLIC avm_sdk avm_plugin PRIVATE yaml-cpp)
