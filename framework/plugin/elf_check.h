// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#ifndef AVM_FRAMEWORK_PLUGIN_ELF_CHECK_H_
#define AVM_FRAMEWORK_PLUGIN_ELF_CHECK_H_

#include <string>

namespace avm::plugin {

// Why the file at `path` is not a shared object this process can load ("not an ELF file",
// "ELF for machine AArch64, this host is x86-64", ...), or "" when it is one. Reads only the
// ELF header, so a foreign file is refused before dlopen sees it.
std::string elf_shared_object_problem(const std::string& path);

}  // namespace avm::plugin

#endif  // AVM_FRAMEWORK_PLUGIN_ELF_CHECK_H_
