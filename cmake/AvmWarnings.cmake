# SPDX-License-Identifier: Apache-2.0
# Copyright 2026 The avm-slam Authors
# avm_set_warnings(target): the project's warning set, applied to every target we own.
function(avm_set_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                              -Wold-style-cast -Woverloaded-virtual>
    $<$<COMPILE_LANGUAGE:C>:-Wall -Wextra -Wpedantic>)
endfunction()
