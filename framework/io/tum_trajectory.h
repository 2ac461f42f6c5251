// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "framework/io/stamped_pose.h"

namespace avm::io {

// TUM trajectory files: one pose per line,
//
//   <stamp> tx ty tz qx qy qz qw
//
// separated by spaces or tabs; lines whose first non-blank character is '#' and blank lines are
// skipped. The stamp is written from int64 nanoseconds by integer formatting as
// `<seconds>.<9 digits>` (negative stamps as `-<seconds>.<9 digits>`, e.g. -1 ns is
// "-0.000000001") and read back into int64 without passing through double: the seconds and
// the fraction digits are parsed as integers; 0 to 9 fraction digits are accepted (fewer are
// right-padded with zeros, "1.5" is 1500000000 ns). Floats are written in the shortest form that
// reads back to the same double (std::to_chars), so write -> read is bit-exact and write ->
// read -> write is byte-exact. Stamps must be strictly increasing.
//
// Thread-safety: all functions are reentrant; they share no state.

// A malformed line. what() is "<file>:<line>: <problem>", line counted from 1. (A file that
// cannot be opened or read is a std::runtime_error, not a format error.)
class TumFormatError : public std::runtime_error {
 public:
  TumFormatError(const std::string& file, int line, const std::string& problem);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string problem_;
};

struct TumReadOptions {
  // Largest accepted deviation of the quaternion norm from 1 [-]. A quaternion whose norm is
  // within 1e-12 of 1 is kept bit-exact (it is a unit quaternion rounded to double); one within
  // this tolerance is normalized (files written with few digits); beyond it, or zero or
  // non-finite, the line is rejected as a non-normalizable quaternion.
  double max_quaternion_norm_error = 1e-3;
};

// Formats a stamp [ns] as `<sec>.<9 digits>`, exactly (integer arithmetic), any int64.
std::string format_tum_stamp(std::int64_t stamp_ns);

// Parses `[-]<sec>[.<up to 9 digits>]` into nanoseconds exactly. Throws std::invalid_argument
// naming the text and the problem (not a decimal number, more than 9 fraction digits, outside
// the int64 nanosecond range).
std::int64_t parse_tum_stamp(std::string_view text);

// One TUM line for `pose`, with a trailing '\n'.
std::string format_tum_line(const StampedPose& pose);

// Reads a trajectory from `in`; `source_name` names it in error messages (usually the path).
// Throws TumFormatError on the first malformed line: wrong column count, a stamp or value that
// is not a number or not finite, a non-normalizable quaternion, a non-increasing stamp.
std::vector<StampedPose> parse_tum_trajectory(std::istream& in, const std::string& source_name,
                                            const TumReadOptions& options = {});

// Reads the file at `path`. Throws std::runtime_error when it cannot be opened or read, and
// TumFormatError (file = path as given) for malformed content.
std::vector<StampedPose> read_tum_trajectory(const std::filesystem::path& path,
                                           const TumReadOptions& options = {});

// Writes `poses` to `out`, each `header_comment` line first as "# <line>". Throws
// std::invalid_argument before writing anything when a pose is not writable: non-finite value,
// quaternion norm off 1 by more than 1e-6, or a stamp not greater than its predecessor's.
void write_tum_trajectory(std::ostream& out, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header_comment = {});

// Writes `poses` to the file at `path` (created or truncated). Throws std::runtime_error when
// the file cannot be written, std::invalid_argument as above.
void write_tum_trajectory(const std::filesystem::path& path, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header_comment = {});

}  // namespace avm::io
