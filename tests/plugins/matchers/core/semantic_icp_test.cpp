// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
//
// Semantic ICP (plugins/matchers/core/semantic_icp.h), both variants through one body:
// recovery of known transforms on synthetic garage scenes (semantic_scene.h), class-awareness,
// the corridor's degeneracy, covariance consistency (NEES) and determinism.
// Bounds are 1.25-1.5x the values measured when the test landed (Release build, command:
// build/matcher/tests/matcher_test --gtest_filter='*SemanticIcp*'); each test's comment gives
// its measured values and seeds.
#include "plugins/matchers/core/semantic_icp.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "tests/plugins/matchers/core/semantic_scene.h"

namespace avm::matchers {
namespace {

using testing::Rng;
using testing::Sampling;

const char* name_of(IcpVariant v) {
  return v == IcpVariant::kPointToPoint ? "icp_point" : "icp_line";
}

IcpOptions options_for(IcpVariant v) { return defaults_for(v); }

// A random pose in the aisle and a guess off it by up to (0.3 m, 0.3 m, 3°) in the world frame.
struct Trial {
  Pose2 truth;
  Pose2 guess;
};
Trial trial(uint64_t seed, double max_offset_m = 0.3, double max_yaw_offset = 3.0 * M_PI / 180) {
  const Rng rng(seed, 7);
  Trial t;
  t.truth = {rng.uniform(-8.0, 8.0, 0), rng.uniform(-1.0, 1.0, 1), rng.uniform(-M_PI, M_PI, 2)};
  t.guess = {t.truth.x + rng.uniform(-max_offset_m, max_offset_m, 3),
             t.truth.y + rng.uniform(-max_offset_m, max_offset_m, 4),
             wrap_angle(t.truth.yaw + rng.uniform(-max_yaw_offset, max_yaw_offset, 5))};
  return t;
}

struct Errors {
  double translation = 0.0;  // [m]
  double yaw = 0.0;          // [rad]
};
Errors errors(const Pose2& estimate, const Pose2& truth) {
  const Eigen::Vector3d e = estimate.local(truth);
  return {e.head<2>().norm(), std::fabs(e.z())};
}

class SemanticIcpTest : public ::testing::TestWithParam<IcpVariant> {};

// Bounds of one variant: 1.5x the measured worst errors; scores at measured - 20 % of (1 - it).
struct Bounds {
  double translation_m;
  double yaw_rad;
  double min_score;
};

// Garage scene with 0.15 m stripes, 30 points/m, σ 0.02 m on source and target, 10 % outliers
// in the source (uniform, classes 1..5); seeds 1..30, guesses off by up to 0.3 m and 3°.
// Measured: icp_point worst 0.0103 m / 0.764 mrad, worst score 0.872, all converged;
//           icp_line  worst 0.0045 m / 0.533 mrad, worst score 0.874, all converged.
TEST_P(SemanticIcpTest, RecoversKnownTransformsOnGarageScenes) {
  const auto scene = testing::garage_scene();
  const Sampling sampling{30.0, 0.02};
  SemanticIcp icp(options_for(GetParam()));
  const std::vector<avm_point> target = testing::sample(scene, sampling, 1000, 0);
  icp.set_target(target.data(), target.size());
  Errors worst;
  double worst_score = 1.0;
  double min_eigenvalue = 1.0;
  int converged = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    const Trial t = trial(seed);
    const auto source = testing::frame(scene, sampling, t.truth, seed, 0.10);
    const IcpResult r = icp.match(source.data(), source.size(), t.guess);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    converged += r.converged ? 1 : 0;
    const Errors e = errors(r.T_target_source, t.truth);
    worst.translation = std::max(worst.translation, e.translation);
    worst.yaw = std::max(worst.yaw, e.yaw);
    worst_score = std::min(worst_score, r.score);
    min_eigenvalue = std::min(min_eigenvalue, r.min_eigenvalue);
    EXPECT_FALSE(r.degenerate) << "seed " << seed << " min eigenvalue " << r.min_eigenvalue;
  }
  std::printf(
      "%s: worst error %.4f m %.3f mrad, worst score %.3f, smallest min eigenvalue %.3f, %d/30 "
      "converged\n",
      name_of(GetParam()), worst.translation, 1e3 * worst.yaw, worst_score, min_eigenvalue,
      converged);
  EXPECT_EQ(converged, 30);
  const Bounds b = GetParam() == IcpVariant::kPointToPoint ? Bounds{0.0155, 1.15e-3, 0.846}
                                                           : Bounds{0.0068, 0.80e-3, 0.848};
  EXPECT_LT(worst.translation, b.translation_m);
  EXPECT_LT(worst.yaw, b.yaw_rad);
  EXPECT_GT(worst_score, b.min_score);
}

// Both robust losses hold 30 % outliers (seeds 31..40, icp_line and icp_point alike).
// Measured worst: icp_point huber 0.0059 m / 0.549 mrad, cauchy 0.0055 m / 0.599 mrad;
//                 icp_line  huber 0.0043 m / 0.371 mrad, cauchy 0.0040 m / 0.374 mrad.
TEST_P(SemanticIcpTest, RobustLossesHoldManyOutliers) {
  const auto scene = testing::garage_scene();
  const Sampling sampling{30.0, 0.02};
  const std::vector<avm_point> target = testing::sample(scene, sampling, 1000, 0);
  for (RobustLoss loss : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
    IcpOptions o = options_for(GetParam());
    o.robust_loss = loss;
    SemanticIcp icp(o);
    icp.set_target(target.data(), target.size());
    Errors worst;
    for (uint64_t seed = 31; seed <= 40; ++seed) {
      const Trial t = trial(seed);
      const auto source = testing::frame(scene, sampling, t.truth, seed, 0.30);
      const IcpResult r = icp.match(source.data(), source.size(), t.guess);
      ASSERT_TRUE(r.failure.empty()) << r.failure;
      const Errors e = errors(r.T_target_source, t.truth);
      worst.translation = std::max(worst.translation, e.translation);
      worst.yaw = std::max(worst.yaw, e.yaw);
    }
    std::printf("%s %s: worst error %.4f m %.3f mrad with 30 %% outliers\n", name_of(GetParam()),
                loss == RobustLoss::kHuber ? "huber" : "cauchy", worst.translation,
                1e3 * worst.yaw);
    EXPECT_LT(worst.translation, 0.009);
    EXPECT_LT(worst.yaw, 0.9e-3);
  }
}

// The source lies, at the guess, exactly on a decoy copy of the scene of another class (and on
// copies of classes 0 and 255, which the source also carries); the true same-class scene is
// 0.5 m and 2.3° away. A class-blind matcher stays on the decoy.
// Measured: icp_point 0.0060 m / 0.774 mrad, icp_line 0.0048 m / 0.706 mrad from the truth,
// both 0.368 m from the decoy (seeds 5, 6, 7).
TEST_P(SemanticIcpTest, CorrespondencesAreClassAware) {
  const std::vector<testing::Stroke> scene = {{1, {0, 0}, {6, 0}, 0.15},
                                              {1, {0, 0}, {0, 4}, 0.15},
                                              {1, {0, 2}, {4, 2}, 0.15},
                                              {1, {0, 4}, {6, 4}, 0.15},
                                              {4, {5, -1}, {5, 1}, 0.3}};
  const Pose2 W{0.4, -0.3, 0.04};  // the decoy: the scene moved by W
  std::vector<testing::Stroke> decoy;
  for (uint8_t c : {uint8_t{2}, uint8_t{0}, uint8_t{255}}) {
    for (const testing::Stroke& st : scene) {
      decoy.push_back({c, W.apply(st.a), W.apply(st.b), st.width});
    }
  }
  const Sampling sampling{40.0, 0.01};
  std::vector<avm_point> target = testing::sample(scene, sampling, 5, 0);
  for (const avm_point& p : testing::sample(decoy, sampling, 6, 0)) {
    target.push_back(p);
  }
  const Pose2 truth{3.0, 2.0, 0.1};
  const Pose2 guess = compose(W, truth);  // guess · s = W · truth · s: on the decoy
  std::vector<avm_point> source;
  const Pose2 T_base_world = truth.inverse();
  for (const avm_point& p : testing::sample(scene, sampling, 7, 0)) {
    const Eigen::Vector2d q = T_base_world.apply(Eigen::Vector2d(p.x, p.y));
    for (uint8_t c : {p.class_id, uint8_t{0}, uint8_t{255}}) {
      source.push_back(testing::make_point(q.x(), q.y(), c));
    }
  }
  SemanticIcp icp(options_for(GetParam()));
  icp.set_target(target.data(), target.size());
  const IcpResult r = icp.match(source.data(), source.size(), guess);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  const Errors to_truth = errors(r.T_target_source, truth);
  const Errors to_decoy = errors(r.T_target_source, guess);
  std::printf("%s: %.4f m %.3f mrad from the truth, %.3f m from the decoy\n", name_of(GetParam()),
              to_truth.translation, 1e3 * to_truth.yaw, to_decoy.translation);
  EXPECT_LT(to_truth.translation, 0.009);
  EXPECT_LT(to_truth.yaw, 1.2e-3);
  EXPECT_GT(to_decoy.translation, 0.3);
}

// Three parallel lines along x (classes 1, 2, 1), 80 m long, seen from (3.0, 0.2, 0.05) with a
// guess off by 0.6 m along the lines, -0.25 m across and +2° (seeds 11, 12).
// Measured (both variants): min eigenvalue 0.003 (threshold 0.05), |v · along| 0.999999,
// along-line x - guess's 1.2e-4 m (the remapped subspace turns slightly between iterations),
// lateral error 0.9 mm / 1.8 mm, yaw error 0.26 / 0.28 mrad (icp_point / icp_line).
TEST_P(SemanticIcpTest, CorridorIsDegenerateAndKeepsTheGuessAlongTheLines) {
  const auto scene = testing::corridor_scene();
  const Sampling sampling{30.0, 0.02};
  const std::vector<avm_point> target = testing::sample(scene, sampling, 11, 0);
  const Pose2 truth{3.0, 0.2, 0.05};
  const Pose2 guess{3.6, -0.05, 0.05 + 2.0 * M_PI / 180.0};
  const auto source = testing::frame(scene, sampling, truth, 12);
  SemanticIcp icp(options_for(GetParam()));
  icp.set_target(target.data(), target.size());
  const IcpResult r = icp.match(source.data(), source.size(), guess);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  const Pose2& T = r.T_target_source;
  // The lines' direction in the source frame, in (x, y, L·rz).
  const Eigen::Vector3d along(std::cos(T.yaw), -std::sin(T.yaw), 0.0);
  const double alignment = std::fabs(along.dot(r.min_eigenvector));
  const Eigen::Vector2d lateral(std::sin(T.yaw), std::cos(T.yaw));
  std::printf(
      "%s: degenerate %d, min eigenvalue %.3f, |v · along| %.6f, along-line x - guess %.2e m, "
      "lateral error %.4f m, yaw error %.3f mrad, along-line sd %.3g m, lateral sd %.4f m, "
      "converged %d in %d\n",
      name_of(GetParam()), int(r.degenerate), r.min_eigenvalue, alignment, T.x - guess.x,
      T.y - truth.y, 1e3 * wrap_angle(T.yaw - truth.yaw),
      std::sqrt(along.head<2>().dot(r.covariance.topLeftCorner<2, 2>() * along.head<2>())),
      std::sqrt(lateral.dot(r.covariance.topLeftCorner<2, 2>() * lateral)), int(r.converged),
      r.iterations);
  EXPECT_TRUE(r.degenerate);
  EXPECT_LT(r.min_eigenvalue, icp.options().degeneracy_threshold);
  EXPECT_GT(alignment, 0.99999);
  EXPECT_LT(std::fabs(T.x - guess.x), 1.8e-4);
  // Nothing measured along the lines: the variance there is the "unmeasured" one.
  EXPECT_GT(along.head<2>().dot(r.covariance.topLeftCorner<2, 2>() * along.head<2>()),
            0.5 * kUnmeasuredVariance);
  // ... while across them it is measured: the lateral sd given the along-line component is
  // millimetres (measured 1.6 / 1.4 mm for icp_point / icp_line; the marginal one, 0.17 m, holds
  // the unmeasured 100 m along the eigenvector's 1.4 mrad tilt from the lines).
  const Eigen::Matrix2d info = r.covariance.topLeftCorner<2, 2>().inverse();
  const double lateral_sd_given_along = 1.0 / std::sqrt(lateral.dot(info * lateral));
  std::printf("lateral sd given along %.4f m\n", lateral_sd_given_along);
  EXPECT_LT(lateral_sd_given_along, 0.0024);
  EXPECT_LT(std::fabs(T.y - truth.y), 0.0027);
  EXPECT_LT(std::fabs(wrap_angle(T.yaw - truth.yaw)), 0.42e-3);
}

struct NeesFigures {
  double mean_nees = 0.0;
  double mean_sigma_m = 0.0;
};

// Mean NEES of the planar covariance over `seeds` trials on the thin-line garage scene.
NeesFigures measure_nees(IcpVariant variant, const Sampling& source_sampling,
                         const Sampling& target_sampling, int seeds) {
  const auto scene = testing::garage_scene(20.0, 0.0);
  SemanticIcp icp(options_for(variant));
  NeesFigures f;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto target = testing::sample(scene, target_sampling, 5000 + seed, 0);
    icp.set_target(target.data(), target.size());
    const Trial t = trial(static_cast<uint64_t>(seed), 0.2, 2.0 * M_PI / 180);
    const auto source = testing::frame(scene, source_sampling, t.truth, 9000 + seed);
    const IcpResult r = icp.match(source.data(), source.size(), t.guess);
    EXPECT_TRUE(r.failure.empty()) << r.failure;
    const Eigen::Vector3d e = r.T_target_source.local(t.truth);
    f.mean_nees += e.dot(r.covariance.ldlt().solve(e)) / seeds;
    f.mean_sigma_m += r.sigma_m / seeds;
  }
  return f;
}

// Covariance consistency: noisy source (σ 0.02 m, 20 points/m, thin lines) against an exact
// target (60 points/m), 100 seeds (1..100); the mean NEES must lie in [0.8, 1.25] x 3.
// Measured: icp_point 3.112, icp_line 3.080 (with covariance_scale 1.5 / 1.2; unscaled 4.67 /
// 3.70, which is how those defaults were set); mean σ̂ 0.0196 m against the true 0.02 m.
TEST_P(SemanticIcpTest, CovarianceIsConsistentAgainstAnExactTarget) {
  const NeesFigures f = measure_nees(GetParam(), {20.0, 0.02}, {60.0, 0.0}, 100);
  std::printf("%s: mean NEES %.3f (dof 3), mean sigma %.4f m\n", name_of(GetParam()), f.mean_nees,
              f.mean_sigma_m);
  EXPECT_GE(f.mean_nees, 0.8 * 3);
  EXPECT_LE(f.mean_nees, 1.25 * 3);
}

// The same with the target as noisy as the source (σ 0.02 m, 20 points/m): the covariance
// treats the target as exact, so NEES grows; the factor is documented here (seeds 1..100).
// Measured: icp_line 5.50 (1.83 x dof: about the 2 that equal source and target noise predict),
// icp_point 15.76 (5.25 x dof: point-to-point also fits the target points' own noise).
// Bounds: 1.5x either way.
TEST_P(SemanticIcpTest, NoisyTargetInflatesNeesByAMeasuredFactor) {
  const NeesFigures f = measure_nees(GetParam(), {20.0, 0.02}, {20.0, 0.02}, 100);
  std::printf("%s: mean NEES %.3f with a noisy target (factor %.2f over dof 3)\n",
              name_of(GetParam()), f.mean_nees, f.mean_nees / 3.0);
  const double measured = GetParam() == IcpVariant::kPointToPoint ? 15.76 : 5.50;
  EXPECT_GT(f.mean_nees, measured / 1.5);
  EXPECT_LT(f.mean_nees, measured * 1.5);
}

// The same inputs give bit-identical results, from one instance twice and from a second one.
TEST_P(SemanticIcpTest, IsDeterministic) {
  const auto scene = testing::garage_scene();
  const Sampling sampling{30.0, 0.02};
  const std::vector<avm_point> target = testing::sample(scene, sampling, 77, 0);
  const Trial t = trial(78);
  const auto source = testing::frame(scene, sampling, t.truth, 79, 0.1);
  SemanticIcp a(options_for(GetParam()));
  SemanticIcp b(options_for(GetParam()));
  a.set_target(target.data(), target.size());
  b.set_target(target.data(), target.size());
  const IcpResult r1 = a.match(source.data(), source.size(), t.guess);
  const IcpResult r2 = a.match(source.data(), source.size(), t.guess);
  const IcpResult r3 = b.match(source.data(), source.size(), t.guess);
  for (const IcpResult* r : {&r2, &r3}) {
    EXPECT_EQ(std::memcmp(&r1.T_target_source, &r->T_target_source, sizeof(Pose2)), 0);
    EXPECT_EQ(std::memcmp(r1.covariance.data(), r->covariance.data(), 9 * sizeof(double)), 0);
    EXPECT_EQ(r1.iterations, r->iterations);
    EXPECT_EQ(std::memcmp(&r1.score, &r->score, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&r1.rmse, &r->rmse, sizeof(double)), 0);
    EXPECT_EQ(r1.overlap_points, r->overlap_points);
  }
}

// Too few points or inliers: a non-converged result that keeps the guess and says why.
TEST_P(SemanticIcpTest, TooLittleDataGivesANonConvergedResultWithTheReason) {
  const auto scene = testing::garage_scene();
  const std::vector<avm_point> target = testing::sample(scene, {30.0, 0.02}, 1, 0);
  SemanticIcp icp(options_for(GetParam()));
  icp.set_target(target.data(), target.size());
  const Pose2 guess{1.0, 2.0, 0.3};
  auto expect_failure = [&](const std::vector<avm_point>& source, const std::string& why) {
    const IcpResult r = icp.match(source.data(), source.size(), guess);
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.failure.find(why), std::string::npos) << r.failure;
    EXPECT_EQ(std::memcmp(&r.T_target_source, &guess, sizeof(Pose2)), 0);
    EXPECT_EQ(r.covariance(0, 0), kUnmeasuredVariance);
    EXPECT_TRUE(r.degenerate);
  };
  expect_failure({}, "the source has 0 points");
  // Only background, ignore and zero-weight points.
  std::vector<avm_point> unusable;
  for (int i = 0; i < 100; ++i) {
    unusable.push_back(testing::make_point(0.1 * i, 0.0, i % 2 == 0 ? 0 : 255));
    unusable.push_back(testing::make_point(0.1 * i, 1.0, 1));
    unusable.back().weight = 0.0f;
  }
  expect_failure(unusable, "the source has 0 points");
  // Paint far from any target paint: no correspondence within the gate.
  std::vector<avm_point> far;
  for (int i = 0; i < 100; ++i) {
    far.push_back(testing::make_point(500.0 + 0.05 * i, 500.0, 1));
  }
  expect_failure(far, "0 correspondences within");
  // A class absent from the target.
  std::vector<avm_point> other_class = testing::frame(scene, {30.0, 0.02}, {0, 0, 0}, 3);
  for (avm_point& p : other_class) {
    p.class_id = 9;
  }
  expect_failure(other_class, "0 correspondences within");
  // An empty target.
  SemanticIcp empty(options_for(GetParam()));
  empty.set_target(nullptr, 0);
  const auto source = testing::frame(scene, {30.0, 0.02}, {0, 0, 0}, 3);
  const IcpResult r = empty.match(source.data(), source.size(), guess);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("the target has 0 points"), std::string::npos) << r.failure;
}

// Invalid input throws, naming what is wrong.
TEST_P(SemanticIcpTest, RejectsInvalidInput) {
  auto message = [](auto&& body) -> std::string {
    try {
      body();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  SemanticIcp icp(options_for(GetParam()));
  std::vector<avm_point> points = testing::sample(testing::garage_scene(), {30.0, 0.02}, 1, 0);
  EXPECT_NE(message([&] { icp.match(points.data(), points.size(), {}); }).find("no target set"),
            std::string::npos);
  std::vector<avm_point> bad = points;
  bad[17].y = std::nanf("");
  EXPECT_NE(message([&] { icp.set_target(bad.data(), bad.size()); }).find("target point 17"),
            std::string::npos);
  EXPECT_FALSE(icp.has_target());
  icp.set_target(points.data(), points.size());
  EXPECT_NE(message([&] { icp.match(bad.data(), bad.size(), {}); }).find("source point 17"),
            std::string::npos);
  bad = points;
  bad[3].weight = -1.0f;
  EXPECT_NE(message([&] { icp.match(bad.data(), bad.size(), {}); }).find("source point 3"),
            std::string::npos);
  EXPECT_NE(message([&] {
              icp.match(points.data(), points.size(), {0.0, std::nan(""), 0.0});
            }).find("initial guess"),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Variants, SemanticIcpTest,
                         ::testing::Values(IcpVariant::kPointToPoint, IcpVariant::kPointToLine),
                         [](const ::testing::TestParamInfo<IcpVariant>& param) {
                           return std::string(name_of(param.param));
                         });

}  // namespace
}  // namespace avm::matchers
