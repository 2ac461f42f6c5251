// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// CsvFile: one of a dataset's line files, read lazily row by row: the CSV files (a header
// line naming the columns, comma-separated rows) and TUM trajectories (space-separated, '#'
// comment lines, no header). Blank lines are skipped; a trailing '\r' is ignored.
//
// Every problem is an sdk::Error whose message starts with the file and position:
//   "<file>:<line>: expected 7 columns (stamp_ns,gyro_x,...), got 6"
//   "<file>:<line>:<column>: field 'ticks_fl': expected integer, got 'abc'"
// (lines and columns from 1; the column is the character position of the field).
//
// Thread-safety: none; one instance per reader.
#ifndef AVM_PLUGINS_SOURCES_DATASET_CSV_FILE_H_
#define AVM_PLUGINS_SOURCES_DATASET_CSV_FILE_H_

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace avm::dataset_source {

enum class LineFormat {
  kCsv,  // a header line equal to the columns joined by ',', then comma-separated rows
  kTum   // space-separated, '#' comments, no header
};

class CsvFile {
 public:
  // Opens `path` and checks the header. Throws sdk::Error when the file is missing or its
  // header differs from `columns`.
  CsvFile(std::string path, std::vector<std::string> columns, LineFormat format = LineFormat::kCsv);

  // Reads the next row; false at the end. Throws for a row with the wrong column count.
  bool next();

  int64_t integer(size_t column) const;
  double real(size_t column) const;  // finite
  // A TUM stamp `[-]<sec>[.<up to 9 digits>]` [s] as int64 nanoseconds, exactly.
  int64_t seconds_as_ns(size_t column) const;

  const std::string& path() const { return path_; }
  int line() const { return line_number_; }
  // "<file>:<line>", for messages about the current row.
  std::string where() const;

 private:
  [[noreturn]] void field_error(size_t column, const std::string& expected) const;
  std::string field(size_t column) const;

  std::string path_;
  std::vector<std::string> columns_;
  LineFormat format_;
  std::ifstream in_;
  std::string line_;
  std::vector<std::pair<size_t, size_t>> fields_;  // offset, length in line_
  int line_number_ = 0;
};

}  // namespace avm::dataset_source

#endif  // AVM_PLUGINS_SOURCES_DATASET_CSV_FILE_H_
