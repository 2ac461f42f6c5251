// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// The files of configs/ compiled into the binary (see embed_files.cmake, which generates the
// table at build time from configs/default.yaml and configs/rigs/*.yaml). Read them through
// source_file.h, which maps "<built-in>/configs/..." onto this table.
#ifndef AVM_FRAMEWORK_CONFIG_EMBEDDED_FILE_H_
#define AVM_FRAMEWORK_CONFIG_EMBEDDED_FILE_H_

#include <cstddef>

namespace avm::config::detail {

struct EmbeddedFile {
  const char* path;  // "configs/default.yaml", relative to the source tree
  const unsigned char* data;
  size_t size;  // [bytes]
};

extern const EmbeddedFile kEmbeddedFiles[];
extern const size_t kEmbeddedFileCount;

}  // namespace avm::config::detail

#endif  // AVM_FRAMEWORK_CONFIG_EMBEDDED_FILE_H_
