// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// PNG encoding with fixed parameters, so that the same pixels always give the same bytes
// (deterministic datasets): zlib level kPngCompression, the default strategy, no text chunks,
// no time chunk. BGR8 becomes an 8-bit RGB PNG (the channel order on disk is PNG's; OpenCV
// swaps), GRAY8 and LABEL8 an 8-bit grey PNG.
//
// Thread-safety: reentrant.
#ifndef AVM_FRAMEWORK_IO_PNG_FILE_H_
#define AVM_FRAMEWORK_IO_PNG_FILE_H_

#include <cstdint>
#include <filesystem>
#include <vector>

#include "avm/sdk/abi.h"

namespace avm::io {

inline constexpr int kPngCompression = 3;  // zlib level 0..9: 3 trades size for encode speed

// Encodes `image` into *png (replaced; its capacity is reused). Throws std::runtime_error when
// the view is malformed or encoding fails.
void encode_png(const avm_image_view& image, std::vector<uint8_t>* png);

// Writes `bytes` to `path` (created or truncated). Throws std::runtime_error naming the path
// and the system's reason (e.g. "No space left on device").
void write_file(const std::filesystem::path& path, const uint8_t* bytes, size_t size);

}  // namespace avm::io

#endif  // AVM_FRAMEWORK_IO_PNG_FILE_H_
