// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "framework/io/tum_trajectory.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace avm::io {
namespace {

std::vector<StampedPose> Parse(const std::string& text, const TumReadOptions& options = {}) {
  std::istringstream in(text);
  return parse_tum_trajectory(in, "traj.txt", options);
}

// The message of the TumFormatError that parsing `text` throws ("" when none is thrown).
std::string ParseError(const std::string& text) {
  try {
    Parse(text);
  } catch (const TumFormatError& e) {
    return e.what();
  }
  return "";
}

// Same bits (so also -0.0 vs 0.0 and NaN payloads distinguished).
bool BitEqual(double a, double b) {
  std::uint64_t bits_a = 0;
  std::uint64_t bits_b = 0;
  std::memcpy(&bits_a, &a, sizeof(double));
  std::memcpy(&bits_b, &b, sizeof(double));
  return bits_a == bits_b;
}

void ExpectBitEqual(const StampedPose& expected, const StampedPose& actual) {
  EXPECT_EQ(expected.stamp_ns, actual.stamp_ns);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(BitEqual(expected.p_ref_body[k], actual.p_ref_body[k])) << "p[" << k << "]";
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(BitEqual(expected.q_ref_body.coeffs()[k], actual.q_ref_body.coeffs()[k]))
        << "q[" << k << "]";
  }
}

std::vector<StampedPose> SamplePoses() {
  std::vector<StampedPose> poses;
  const std::vector<std::int64_t> stamps = {
      -1500000000, -1, 0, 7, 1700000000123456789, std::numeric_limits<std::int64_t>::max()};
  for (std::size_t k = 0; k < stamps.size(); ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double a = 0.1 + 1.0 / 3.0 * static_cast<double>(k);
    T.linear() = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(a / 7.0, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3d(a * 1e5, -a / 3.0, 1e-300 * a);
    poses.push_back(StampedPose::from_isometry(stamps[k], T));
  }
  poses[2].p_ref_body.z() = -0.0;  // the sign of zero survives too
  return poses;
}

TEST(TumTrajectory, FormatsStampsByIntegerArithmetic) {
  EXPECT_EQ(format_tum_stamp(1700000000123456789), "1700000000.123456789");
  EXPECT_EQ(format_tum_stamp(0), "0.000000000");
  EXPECT_EQ(format_tum_stamp(5), "0.000000005");
  EXPECT_EQ(format_tum_stamp(-1), "-0.000000001");
  EXPECT_EQ(format_tum_stamp(-1500000000), "-1.500000000");
  EXPECT_EQ(format_tum_stamp(std::numeric_limits<std::int64_t>::max()), "9223372036.854775807");
  EXPECT_EQ(format_tum_stamp(std::numeric_limits<std::int64_t>::min()), "-9223372036.854775808");
}

TEST(TumTrajectory, ParsesStampsIntoExactNanoseconds) {
  // 1700000000.123456789 is not representable as a double (spacing 2.4e-7 s there).
  EXPECT_EQ(parse_tum_stamp("1700000000.123456789"), 1700000000123456789);
  EXPECT_EQ(parse_tum_stamp("1.5"), 1500000000);
  EXPECT_EQ(parse_tum_stamp("2"), 2000000000);
  EXPECT_EQ(parse_tum_stamp("2."), 2000000000);
  EXPECT_EQ(parse_tum_stamp("0.000001"), 1000);
  EXPECT_EQ(parse_tum_stamp("-0.000000001"), -1);
  EXPECT_EQ(parse_tum_stamp("-1.5"), -1500000000);
  EXPECT_EQ(parse_tum_stamp("9223372036.854775807"), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(parse_tum_stamp("-9223372036.854775808"), std::numeric_limits<std::int64_t>::min());
}

TEST(TumTrajectory, RejectsMalformedStamps) {
  const auto message = [](const std::string& text) -> std::string {
    try {
      parse_tum_stamp(text);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message("1.0123456789"),
            "timestamp '1.0123456789' has 10 fraction digits; at most 9 (nanoseconds) are "
            "representable");
  EXPECT_EQ(message("1e9"), "timestamp '1e9' is not a decimal number [-]<seconds>[.<fraction>]");
  EXPECT_EQ(message(".5"), "timestamp '.5' is not a decimal number [-]<seconds>[.<fraction>]");
  EXPECT_EQ(message("-"), "timestamp '-' is not a decimal number [-]<seconds>[.<fraction>]");
  EXPECT_EQ(message("1.2.3"),
            "timestamp '1.2.3' is not a decimal number [-]<seconds>[.<fraction>]");
  EXPECT_EQ(message("9223372036.854775808"),
            "timestamp '9223372036.854775808' is outside the int64 nanosecond range");
  EXPECT_EQ(message("99999999999999999999999"),
            "timestamp '99999999999999999999999' is outside the int64 nanosecond range");
}

TEST(TumTrajectory, WriteReadIsBitExactAndRewriteIsByteExact) {
  const std::vector<StampedPose> poses = SamplePoses();
  std::ostringstream first;
  write_tum_trajectory(first, poses, {"stamp tx ty tz qx qy qz qw"});
  const std::vector<StampedPose> read = Parse(first.str());
  ASSERT_EQ(read.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    SCOPED_TRACE(k);
    ExpectBitEqual(poses[k], read[k]);
  }
  std::ostringstream second;
  write_tum_trajectory(second, read, {"stamp tx ty tz qx qy qz qw"});
  EXPECT_EQ(first.str(), second.str());
}

TEST(TumTrajectory, WritesTheDocumentedLineFormat) {
  StampedPose pose;
  pose.stamp_ns = 1700000000123456789;
  pose.p_ref_body = Eigen::Vector3d(0.1, -2.5, 0.0);
  pose.q_ref_body = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);  // (w, x, y, z)
  EXPECT_EQ(format_tum_line(pose), "1700000000.123456789 0.1 -2.5 0 0.5 -0.5 0.5 0.5\n");
}

TEST(TumTrajectory, FileRoundTripIsByteExact) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "tum_io_test";
  std::filesystem::create_directories(dir);
  const std::vector<StampedPose> poses = SamplePoses();
  write_tum_trajectory(dir / "a.txt", poses);
  const std::vector<StampedPose> read = read_tum_trajectory(dir / "a.txt");
  ASSERT_EQ(read.size(), poses.size());
  EXPECT_EQ(read[4].stamp_ns, 1700000000123456789);
  write_tum_trajectory(dir / "b.txt", read);
  const auto slurp = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(slurp(dir / "a.txt"), slurp(dir / "b.txt"));
}

TEST(TumTrajectory, SkipsCommentsBlankLinesAndAcceptsTabsAndCrlf) {
  const std::vector<StampedPose> poses = Parse(
      "# timestamp tx ty tz qx qy qz qw\n"
      "\n"
      "   \t\n"
      "  # indented comment\n"
      "1.5\t1 2 3  0 0 0 1\r\n"
      "2 4 5 6 0 0 1 0\n");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].stamp_ns, 1500000000);
  EXPECT_EQ(poses[0].p_ref_body, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(poses[1].stamp_ns, 2000000000);
  EXPECT_EQ(poses[1].q_ref_body.z(), 1.0);
}

TEST(TumTrajectory, NormalizesShortQuaternionsAndKeepsUnitOnesBitExact) {
  const std::vector<StampedPose> poses = Parse(
      "1 0 0 0 0 0 0.707107 0.707107\n"
      "2 0 0 0 0 0 0.70710678118654757 0.70710678118654757\n");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_NEAR(poses[0].q_ref_body.norm(), 1.0, 1e-15);
  EXPECT_NE(poses[0].q_ref_body.z(), 0.707107);             // normalized
  EXPECT_EQ(poses[1].q_ref_body.z(), 0.70710678118654757);  // kept as written
}

TEST(TumTrajectory, MalformedLinesNameFileLineAndProblem) {
  EXPECT_EQ(ParseError("# header\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n"),
            "traj.txt:3: expected 8 columns (stamp tx ty tz qx qy qz qw), found 7");
  EXPECT_EQ(ParseError("1 0 0 0 0 0 0 1 0.5\n"),
            "traj.txt:1: expected 8 columns (stamp tx ty tz qx qy qz qw), found 9");
  EXPECT_EQ(ParseError("\n1 0 abc 0 0 0 0 1\n"),
            "traj.txt:2: column 3 (ty) 'abc' is not a finite number");
  EXPECT_EQ(ParseError("1 0 0 0 0 0 0 nan\n"),
            "traj.txt:1: column 8 (qw) 'nan' is not a finite number");
  EXPECT_EQ(ParseError("1 0 0 1.5x 0 0 0 1\n"),
            "traj.txt:1: column 4 (tz) '1.5x' is not a finite number");
  EXPECT_EQ(ParseError("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 0\n"),
            "traj.txt:2: quaternion (qx qy qz qw) has norm 0, not normalizable within 0.001");
  EXPECT_EQ(ParseError("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 2\n"),
            "traj.txt:2: quaternion (qx qy qz qw) has norm 2, not normalizable within 0.001");
  EXPECT_EQ(ParseError("1 0 0 0 0 0 0 1\n# c\n1.0 0 0 0 0 0 0 1\n"),
            "traj.txt:3: non-increasing timestamp 1.000000000 after 1.000000000 (line 1)");
  EXPECT_EQ(ParseError("2 0 0 0 0 0 0 1\n1.999999999 0 0 0 0 0 0 1\n"),
            "traj.txt:2: non-increasing timestamp 1.999999999 after 2.000000000 (line 1)");
  EXPECT_EQ(ParseError("1,5 0 0 0 0 0 0 1\n"),
            "traj.txt:1: timestamp '1,5' is not a decimal number [-]<seconds>[.<fraction>]");
}

TEST(TumTrajectory, FormatErrorCarriesFileAndLine) {
  try {
    Parse("1 0 0 0 0 0 0 1\n\n2 x 0 0 0 0 0 1\n");
    FAIL() << "no exception";
  } catch (const TumFormatError& e) {
    EXPECT_EQ(e.file(), "traj.txt");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.problem(), "column 2 (tx) 'x' is not a finite number");
  }
}

TEST(TumTrajectory, ReadErrorsNameThePath) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "tum_io_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path bad = dir / "bad.txt";
  std::ofstream(bad) << "1 0 0 0 0 0 0 1\n2 0 0 0\n";
  try {
    read_tum_trajectory(bad);
    FAIL() << "no exception";
  } catch (const TumFormatError& e) {
    EXPECT_EQ(std::string(e.what()),
              bad.string() + ":2: expected 8 columns (stamp tx ty tz qx qy qz qw), found 4");
  }
  try {
    read_tum_trajectory(dir / "missing.txt");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open trajectory file '" +
                                         (dir / "missing.txt").string() +
                                         "': No such file or directory");
  }
}

TEST(TumTrajectory, WriterRejectsWhatTheReaderWouldReject) {
  std::vector<StampedPose> poses(2);
  poses[0].stamp_ns = 10;
  poses[1].stamp_ns = 10;
  std::ostringstream out;
  try {
    write_tum_trajectory(out, poses);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write pose 1 (stamp 0.000000010): stamp not greater than 0.000000010");
  }
  poses[1].stamp_ns = 11;
  poses[1].p_ref_body.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_tum_trajectory(out, poses), std::invalid_argument);
  poses[1].p_ref_body.x() = 0.0;
  poses[1].q_ref_body.coeffs() *= 2.0;
  EXPECT_THROW(write_tum_trajectory(out, poses), std::invalid_argument);
  EXPECT_TRUE(out.str().empty());  // nothing written before validation passed
}

}  // namespace
}  // namespace avm::io
