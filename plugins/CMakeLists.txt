# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# plugins/<family>/<name>/: one shared object each, built with avm_add_plugin() into
# ${AVM_PLUGIN_OUTPUT_DIR} and installed into ${AVM_PLUGIN_INSTALL_DIR}. Plugins see only sdk/.
file(GLOB _plugin_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
list(SORT _plugin_lists)
foreach(_list IN LISTS _plugin_lists)
  get_filename_component(_dir ${_list} DIRECTORY)
  add_subdirectory(${_dir})
endforeach()
