# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# scripts/ablation.py --quick end to end: one layout, a ~260 m drive, every variant of the
# ablation (docs/results.md's ablation section) into the build tree. It fails when any run fails
# or the section it writes lacks one of its tables. About 2.5 minutes on 2 cores.
add_test(NAME ablation_quick
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/ablation.py --quick
                 --avm-slam $<TARGET_FILE:avm-slam> --plugin-dir ${AVM_PLUGIN_OUTPUT_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick
                 --out ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick.md)
set_tests_properties(ablation_quick PROPERTIES LABELS "integration;scripts" TIMEOUT 3600
                     PROCESSORS 2 FIXTURES_SETUP ablation_quick_runs)
# The same again with --resume: every command is found finished by its marker and none runs.
add_test(NAME ablation_quick_resume
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/ablation.py --quick --resume
                 --avm-slam $<TARGET_FILE:avm-slam> --plugin-dir ${AVM_PLUGIN_OUTPUT_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick
                 --out ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick_resume.md)
set_tests_properties(ablation_quick_resume PROPERTIES LABELS "scripts" TIMEOUT 120
                     FIXTURES_REQUIRED ablation_quick_runs
                     PASS_REGULAR_EXPRESSION "ran 0 commands, reused [1-9][0-9]* \\(--resume\\)")
# Once more with --perception-from the first run's folder: every recording replays its perception
# from that run's caches, and the section says so (it is printed only when every run succeeded).
add_test(NAME ablation_quick_from_caches
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/ablation.py --quick
                 --perception-from ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick
                 --avm-slam $<TARGET_FILE:avm-slam> --plugin-dir ${AVM_PLUGIN_OUTPUT_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick_from_caches
                 --out ${CMAKE_CURRENT_BINARY_DIR}/ablation_quick_from_caches.md)
set_tests_properties(ablation_quick_from_caches PROPERTIES LABELS "integration;scripts"
                     TIMEOUT 3600 PROCESSORS 2 FIXTURES_REQUIRED ablation_quick_runs
                     PASS_REGULAR_EXPRESSION "The recordings replay their perception")
# What the test runs, built with the default target (a script test has no executable to hang
# the dependencies on): the command and the plugins configs/loop_1km.yaml and the small rig load.
add_custom_target(ablation_quick_dependencies ALL)
add_dependencies(ablation_quick_dependencies avm-slam garage_sim kannala_brandt specular classical
                 imu wheel imu_wheel icp_line spq ordinary)
