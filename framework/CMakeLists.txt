# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# One target per folder (DESIGN.md §2). Folders are added once they exist, so an area under
# construction never breaks the build of the others.
foreach(_area io eval plugin config rig runtime pipeline app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_area}/CMakeLists.txt)
    add_subdirectory(${_area})
  endif()
endforeach()
