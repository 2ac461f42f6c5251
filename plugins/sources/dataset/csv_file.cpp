// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/dataset/csv_file.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "avm/sdk/status.h"

namespace avm::dataset_source {
namespace {

std::string joined(const std::vector<std::string>& columns, char separator) {
  std::string out;
  for (const auto& c : columns) {
    out += (out.empty() ? "" : std::string(1, separator)) + c;
  }
  return out;
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t") == std::string::npos; }

}  // namespace

CsvFile::CsvFile(std::string path, std::vector<std::string> columns, LineFormat format)
    : path_(std::move(path)), columns_(std::move(columns)), format_(format), in_(path_) {
  if (!in_) {
    throw sdk::invalid_argument(path_ + ": missing or unreadable");
  }
  if (format_ == LineFormat::kTum) {
    return;
  }
  const std::string expected = joined(columns_, ',');
  std::string header;
  if (!std::getline(in_, header)) {
    throw sdk::invalid_argument(path_ + ":1: empty file; expected the header '" + expected + "'");
  }
  line_number_ = 1;
  if (!header.empty() && header.back() == '\r') {
    header.pop_back();
  }
  if (header != expected) {
    throw sdk::invalid_argument(path_ + ":1: header '" + header + "' differs from the expected '" +
                                expected + "'");
  }
}

bool CsvFile::next() {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (!line_.empty() && line_.back() == '\r') {
      line_.pop_back();
    }
    if (blank(line_) ||
        (format_ == LineFormat::kTum && line_[line_.find_first_not_of(" \t")] == '#')) {
      continue;
    }
    fields_.clear();
    if (format_ == LineFormat::kCsv) {
      for (size_t start = 0;;) {
        const size_t end = line_.find(',', start);
        fields_.emplace_back(start, (end == std::string::npos ? line_.size() : end) - start);
        if (end == std::string::npos) {
          break;
        }
        start = end + 1;
      }
    } else {
      for (size_t start = line_.find_first_not_of(" \t"); start != std::string::npos;) {
        const size_t end = line_.find_first_of(" \t", start);
        fields_.emplace_back(start, (end == std::string::npos ? line_.size() : end) - start);
        start = end == std::string::npos ? end : line_.find_first_not_of(" \t", end);
      }
    }
    if (fields_.size() != columns_.size()) {
      throw sdk::invalid_argument(where() + ": expected " + std::to_string(columns_.size()) +
                                  " columns (" + joined(columns_, ',') + "), got " +
                                  std::to_string(fields_.size()));
    }
    return true;
  }
  if (in_.bad()) {
    throw sdk::Error(AVM_ERROR_RUNTIME,
                     path_ + ": read error after line " + std::to_string(line_number_));
  }
  return false;
}

std::string CsvFile::where() const { return path_ + ":" + std::to_string(line_number_); }

std::string CsvFile::field(size_t column) const {
  return line_.substr(fields_.at(column).first, fields_.at(column).second);
}

void CsvFile::field_error(size_t column, const std::string& expected) const {
  throw sdk::invalid_argument(where() + ":" + std::to_string(fields_.at(column).first + 1) +
                              ": field '" + columns_.at(column) + "': expected " + expected +
                              ", got '" + field(column) + "'");
}

int64_t CsvFile::integer(size_t column) const {
  const auto [offset, length] = fields_.at(column);
  const char* begin = line_.data() + offset;
  int64_t value = 0;
  const auto result = std::from_chars(begin, begin + length, value);
  if (result.ec != std::errc() || result.ptr != begin + length || length == 0) {
    field_error(column, "integer");
  }
  return value;
}

double CsvFile::real(size_t column) const {
  const auto [offset, length] = fields_.at(column);
  const char* begin = line_.data() + offset;
  double value = 0.0;
  const auto result = std::from_chars(begin, begin + length, value);
  if (result.ec != std::errc() || result.ptr != begin + length || length == 0 ||
      !std::isfinite(value)) {
    field_error(column, "a finite number");
  }
  return value;
}

int64_t CsvFile::seconds_as_ns(size_t column) const {
  const std::string text = field(column);
  const bool negative = !text.empty() && text[0] == '-';
  const size_t dot = text.find('.');
  const std::string whole = text.substr(
      negative ? 1 : 0, dot == std::string::npos ? std::string::npos : dot - (negative ? 1 : 0));
  std::string fraction = dot == std::string::npos ? "" : text.substr(dot + 1);
  const auto digits = [](const std::string& s) {
    return s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (whole.empty() || !digits(whole) || !digits(fraction) || fraction.size() > 9 ||
      (dot != std::string::npos && fraction.empty())) {
    field_error(column, "seconds as <sec>.<up to 9 digits>");
  }
  fraction.resize(9, '0');
  int64_t seconds = 0, nanos = 0;
  const auto parsed = std::from_chars(whole.data(), whole.data() + whole.size(), seconds);
  std::from_chars(fraction.data(), fraction.data() + 9, nanos);
  constexpr int64_t kMax = std::numeric_limits<int64_t>::max() / 1'000'000'000 - 1;
  if (parsed.ec != std::errc() || seconds > kMax) {
    field_error(column, "seconds within the int64 nanosecond range");
  }
  const int64_t ns = seconds * 1'000'000'000 + nanos;
  return negative ? -ns : ns;
}

}  // namespace avm::dataset_source
