// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/io/tum_trajectory.h"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <system_error>

namespace avm::io {
namespace {

constexpr std::uint64_t kNanosPerSecond = 1000000000ULL;
constexpr int kColumnCount = 8;
constexpr std::array<const char*, kColumnCount> kColumnNames = {"stamp", "tx", "ty", "tz",
                                                                "qx",    "qy", "qz", "qw"};
// A unit quaternion rounded to double has |norm - 1| of a few 1e-16; anything within this is
// kept as written so a round trip stays bit-exact.
constexpr double kUnitNormTolerance = 1e-12;
// What the writer accepts: a quaternion meant to be unit (not a few-digit approximation).
constexpr double kWriteNormTolerance = 1e-6;

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::vector<std::string_view> SplitColumns(std::string_view line) {
  std::vector<std::string_view> columns;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsBlank(line[i])) {
      ++i;
    }
    const std::size_t begin = i;
    while (i < line.size() && !IsBlank(line[i])) {
      ++i;
    }
    if (i > begin) {
      columns.push_back(line.substr(begin, i - begin));
    }
  }
  return columns;
}

// Parses a finite double from the whole of `text` (locale-independent). Returns false when the
// text is not a number, has trailing characters or is not finite.
bool ParseFiniteDouble(std::string_view text, double* value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
  }
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

void AppendDouble(double value, std::string* out) {
  std::array<char, 32> buffer{};
  const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  // 32 characters hold any double's shortest representation ("-2.2250738585072014e-308").
  (void)ec;
  out->append(buffer.data(), ptr);
}

std::string FormatNumber(double value) {
  std::string text;
  AppendDouble(value, &text);
  return text;
}

std::string Quoted(std::string_view text) {
  std::string quoted = "'";
  quoted.append(text);
  quoted.push_back('\'');
  return quoted;
}

bool AllFinite(const StampedPose& pose) {
  return pose.p_ref_body.allFinite() && pose.q_ref_body.coeffs().allFinite();
}

}  // namespace

TumFormatError::TumFormatError(const std::string& file, int line, const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + problem),
      file_(file),
      line_(line),
      problem_(problem) {}

std::string format_tum_stamp(std::int64_t stamp_ns) {
  // The magnitude as unsigned, so that INT64_MIN (whose negation overflows int64) is exact.
  const bool negative = stamp_ns < 0;
  const std::uint64_t magnitude = negative ? ~static_cast<std::uint64_t>(stamp_ns) + 1ULL
                                           : static_cast<std::uint64_t>(stamp_ns);
  const std::uint64_t seconds = magnitude / kNanosPerSecond;
  const std::uint64_t fraction = magnitude % kNanosPerSecond;

  std::array<char, 32> buffer{};
  char* p = buffer.data();
  if (negative) {
    *p++ = '-';
  }
  p = std::to_chars(p, buffer.data() + buffer.size(), seconds).ptr;
  *p++ = '.';
  // Nine digits, zero-padded, written from the least significant end.
  std::uint64_t rest = fraction;
  for (int digit = 8; digit >= 0; --digit) {
    p[digit] = static_cast<char>('0' + rest % 10);
    rest /= 10;
  }
  p += 9;
  return std::string(buffer.data(), p);
}

std::int64_t parse_tum_stamp(std::string_view text) {
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument("timestamp " + Quoted(text) + " " + why);
  };
  std::string_view rest = text;
  bool negative = false;
  if (!rest.empty() && (rest.front() == '-' || rest.front() == '+')) {
    negative = rest.front() == '-';
    rest.remove_prefix(1);
  }
  const std::size_t dot = rest.find('.');
  const std::string_view seconds_text = rest.substr(0, dot);
  const std::string_view fraction_text =
      dot == std::string_view::npos ? std::string_view() : rest.substr(dot + 1);
  const auto all_digits = [](std::string_view s) {
    for (const char c : s) {
      if (c < '0' || c > '9') {
        return false;
      }
    }
    return true;
  };
  if (seconds_text.empty() || !all_digits(seconds_text) || !all_digits(fraction_text)) {
    throw fail("is not a decimal number [-]<seconds>[.<fraction>]");
  }
  if (fraction_text.size() > 9) {
    throw fail("has " + std::to_string(fraction_text.size()) +
               " fraction digits; at most 9 (nanoseconds) are representable");
  }

  // Largest magnitude representable: 2^63 - 1 for positive stamps, 2^63 for negative ones.
  const std::uint64_t limit =
      static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + (negative ? 1 : 0);
  std::uint64_t seconds = 0;
  const auto [end, ec] =
      std::from_chars(seconds_text.data(), seconds_text.data() + seconds_text.size(), seconds);
  (void)end;
  std::uint64_t fraction = 0;
  for (std::size_t i = 0; i < 9; ++i) {
    fraction = fraction * 10 + (i < fraction_text.size() ? fraction_text[i] - '0' : 0);
  }
  if (ec != std::errc() || seconds > (limit - fraction) / kNanosPerSecond) {
    throw fail("is outside the int64 nanosecond range");
  }
  const std::uint64_t magnitude = seconds * kNanosPerSecond + fraction;
  // Two's complement negation in unsigned arithmetic, well defined also for 2^63.
  return negative ? static_cast<std::int64_t>(~magnitude + 1ULL)
                  : static_cast<std::int64_t>(magnitude);
}

std::string format_tum_line(const StampedPose& pose) {
  std::string line = format_tum_stamp(pose.stamp_ns);
  const Eigen::Vector3d& p = pose.p_ref_body;
  const Eigen::Quaterniond& q = pose.q_ref_body;
  for (const double value : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) {
    line.push_back(' ');
    AppendDouble(value, &line);
  }
  line.push_back('\n');
  return line;
}

std::vector<StampedPose> parse_tum_trajectory(std::istream& in, const std::string& source_name,
                                            const TumReadOptions& options) {
  std::vector<StampedPose> poses;
  std::string line;
  int line_number = 0;
  int previous_line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string_view> columns = SplitColumns(line);
    if (columns.empty() || columns.front().front() == '#') {
      continue;
    }
    const auto fail = [&](const std::string& problem) {
      return TumFormatError(source_name, line_number, problem);
    };
    if (columns.size() != kColumnCount) {
      throw fail("expected 8 columns (stamp tx ty tz qx qy qz qw), found " +
                 std::to_string(columns.size()));
    }

    StampedPose pose;
    try {
      pose.stamp_ns = parse_tum_stamp(columns[0]);
    } catch (const std::invalid_argument& e) {
      throw fail(e.what());
    }
    std::array<double, kColumnCount> values{};
    for (int c = 1; c < kColumnCount; ++c) {
      if (!ParseFiniteDouble(columns[c], &values[c])) {
        throw fail("column " + std::to_string(c + 1) + " (" + kColumnNames[c] + ") " +
                   Quoted(columns[c]) + " is not a finite number");
      }
    }
    pose.p_ref_body = Eigen::Vector3d(values[1], values[2], values[3]);
    // Eigen's Quaterniond constructor takes (w, x, y, z); the file holds x y z w.
    pose.q_ref_body = Eigen::Quaterniond(values[7], values[4], values[5], values[6]);
    const double norm = pose.q_ref_body.norm();
    const double norm_error = std::abs(norm - 1.0);
    if (!(norm_error <= options.max_quaternion_norm_error)) {
      throw fail("quaternion (qx qy qz qw) has norm " + FormatNumber(norm) +
                 ", not normalizable within " + FormatNumber(options.max_quaternion_norm_error));
    }
    if (norm_error > kUnitNormTolerance) {
      pose.q_ref_body.coeffs() /= norm;
    }

    if (!poses.empty() && pose.stamp_ns <= poses.back().stamp_ns) {
      throw fail("non-increasing timestamp " + format_tum_stamp(pose.stamp_ns) + " after " +
                 format_tum_stamp(poses.back().stamp_ns) + " (line " +
                 std::to_string(previous_line_number) + ")");
    }
    poses.push_back(pose);
    previous_line_number = line_number;
  }
  if (in.bad()) {
    throw std::runtime_error("error reading trajectory " + Quoted(source_name));
  }
  return poses;
}

std::vector<StampedPose> read_tum_trajectory(const std::filesystem::path& path,
                                           const TumReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot open trajectory file " + Quoted(path.string()) + ": " +
                             std::strerror(errno));
  }
  return parse_tum_trajectory(in, path.string(), options);
}

void write_tum_trajectory(std::ostream& out, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header_comment) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const StampedPose& pose = poses[i];
    const std::string where =
        "pose " + std::to_string(i) + " (stamp " + format_tum_stamp(pose.stamp_ns) + ")";
    if (!AllFinite(pose)) {
      throw std::invalid_argument("cannot write " + where + ": non-finite value");
    }
    const double norm = pose.q_ref_body.norm();
    if (std::abs(norm - 1.0) > kWriteNormTolerance) {
      throw std::invalid_argument("cannot write " + where + ": quaternion norm " +
                                  FormatNumber(norm) + " is not 1; normalize it first");
    }
    if (i > 0 && pose.stamp_ns <= poses[i - 1].stamp_ns) {
      throw std::invalid_argument("cannot write " + where + ": stamp not greater than " +
                                  format_tum_stamp(poses[i - 1].stamp_ns));
    }
  }
  for (const std::string& comment : header_comment) {
    out << "# " << comment << '\n';
  }
  for (const StampedPose& pose : poses) {
    out << format_tum_line(pose);
  }
}

void write_tum_trajectory(const std::filesystem::path& path, const std::vector<StampedPose>& poses,
                        const std::vector<std::string>& header_comment) {
  std::ostringstream text;
  write_tum_trajectory(text, poses, header_comment);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error("cannot open " + Quoted(path.string()) +
                             " for writing: " + std::strerror(errno));
  }
  out << text.str();
  out.close();
  if (!out) {
    throw std::runtime_error("error writing " + Quoted(path.string()));
  }
}

}  // namespace avm::io
