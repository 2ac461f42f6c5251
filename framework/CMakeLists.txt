# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# One target per folder (DESIGN.md §2), in dependency order.
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(plugin)
add_subdirectory(config)
add_subdirectory(rig)
add_subdirectory(runtime)
add_subdirectory(frontend)
add_subdirectory(backend)
add_subdirectory(mapping)
add_subdirectory(dds)
add_subdirectory(pipeline)
add_subdirectory(dataset)
add_subdirectory(app)
