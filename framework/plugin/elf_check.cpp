// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/elf_check.h"

#include <elf.h>

#include <cstring>
#include <fstream>

namespace avm::plugin {
namespace {

#if defined(__x86_64__)
constexpr uint16_t kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr uint16_t kHostMachine = EM_AARCH64;
#elif defined(__riscv)
constexpr uint16_t kHostMachine = EM_RISCV;
#else
#error "avm-slam: add this architecture's ELF machine to elf_check.cpp"
#endif

std::string machine_name(uint16_t machine) {
  switch (machine) {
    case EM_X86_64:
      return "x86-64";
    case EM_386:
      return "i386";
    case EM_AARCH64:
      return "AArch64";
    case EM_ARM:
      return "ARM";
    case EM_RISCV:
      return "RISC-V";
    case EM_PPC64:
      return "PowerPC64";
    default:
      return "machine " + std::to_string(machine);
  }
}

}  // namespace

std::string elf_shared_object_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return "cannot be opened for reading";
  }
  Elf64_Ehdr header{};
  in.read(reinterpret_cast<char*>(&header), sizeof header);
  const std::streamsize got = in.gcount();
  if (got < EI_NIDENT || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) {
    return "not an ELF file";
  }
  const bool host64 = sizeof(void*) == 8;
  if ((header.e_ident[EI_CLASS] == ELFCLASS64) != host64) {
    return std::string(header.e_ident[EI_CLASS] == ELFCLASS64 ? "64" : "32") +
           "-bit ELF, this host is " + (host64 ? "64" : "32") + "-bit";
  }
  if (got < static_cast<std::streamsize>(sizeof header)) {
    return "truncated ELF header";
  }
  if (header.e_ident[EI_DATA] != ELFDATA2LSB) {
    return "big-endian ELF, this host is little-endian";
  }
  if (header.e_machine != kHostMachine) {
    return "ELF for " + machine_name(header.e_machine) + ", this host is " +
           machine_name(kHostMachine);
  }
  if (header.e_type != ET_DYN) {
    return header.e_type == ET_EXEC
               ? "an executable, not a shared object"
               : "ELF type " + std::to_string(header.e_type) + ", not a shared object";
  }
  return "";
}

}  // namespace avm::plugin
