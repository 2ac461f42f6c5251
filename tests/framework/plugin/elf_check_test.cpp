// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/plugin/elf_check.h"

#include <elf.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace avm::plugin {
namespace {

const std::string kGood = std::string(AVM_TEST_PLUGIN_DIR) + "/good/libtest_pinhole.so";

std::string write_copy_with(const std::string& name, const std::function<void(Elf64_Ehdr*)>& edit) {
  std::ifstream in(kGood, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  edit(reinterpret_cast<Elf64_Ehdr*>(bytes.data()));
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

TEST(ElfCheck, AcceptsAHostSharedObject) { EXPECT_EQ(elf_shared_object_problem(kGood), ""); }

TEST(ElfCheck, RefusesATextFile) {
  const std::string path = ::testing::TempDir() + "text.so";
  std::ofstream(path) << "hello\n";
  EXPECT_EQ(elf_shared_object_problem(path), "not an ELF file");
}

TEST(ElfCheck, RefusesAnotherMachine) {
  const auto path = write_copy_with("aarch64.so", [](Elf64_Ehdr* h) { h->e_machine = EM_AARCH64; });
  EXPECT_EQ(elf_shared_object_problem(path), "ELF for AArch64, this host is x86-64");
}

TEST(ElfCheck, Refuses32Bit) {
  const auto path =
      write_copy_with("elf32.so", [](Elf64_Ehdr* h) { h->e_ident[EI_CLASS] = ELFCLASS32; });
  EXPECT_EQ(elf_shared_object_problem(path), "32-bit ELF, this host is 64-bit");
}

TEST(ElfCheck, RefusesAnExecutable) {
  const auto path = write_copy_with("exec.so", [](Elf64_Ehdr* h) { h->e_type = ET_EXEC; });
  EXPECT_EQ(elf_shared_object_problem(path), "an executable, not a shared object");
}

TEST(ElfCheck, RefusesAMissingFile) {
  EXPECT_EQ(elf_shared_object_problem("/nonexistent/libx.so"), "cannot be opened for reading");
}

}  // namespace
}  // namespace avm::plugin
