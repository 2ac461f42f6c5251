// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The avm-slam Authors
#include "plugins/sources/garage_sim/sim/lookalike.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <stdexcept>

#include "plugins/sources/garage_sim/sim/world_generator.h"

namespace avm::sim {
namespace {

constexpr uint64_t kSeed = 7;

LookalikeReport report_for(double repetition) {
  WorldParams params;
  params.repetition = repetition;
  return find_lookalikes(generate_world(params, kSeed), LookalikeParams{});
}

// Measured (seed 7, default WorldParams and LookalikeParams, garage_sim_lookalike_test):
// 344 places, 269 described, 89 look-alike pairs (80 across aisles), 53.2 % of the described
// places have a look-alike. Bounds: pairs ≥ 89 / 1.4, fraction ≥ 0.532 − 0.2 · 0.468.
TEST(Lookalike, DefaultRepetitionMakesLookalikesCommon) {
  const LookalikeReport r = report_for(WorldParams{}.repetition);
  std::printf("places %zu described %d bare %d pairs %zu cross-aisle %d fraction %.3f\n",
              r.places.size(), r.described_places, r.bare_places, r.pairs.size(),
              r.cross_aisle_pairs, r.fraction_with_lookalike);
  EXPECT_GE(r.pairs.size(), 64u);
  EXPECT_GE(r.fraction_with_lookalike, 0.44);
  EXPECT_GT(r.bare_places, 20);  // the bare ring road and cross aisles
  for (const LookalikePair& pair : r.pairs) {
    EXPECT_LT(pair.a, pair.b);
    EXPECT_GE(pair.iou, 0.8);
    EXPECT_GT((r.places[pair.a].centre - r.places[pair.b].centre).norm(), 20.0);
  }
}

// Measured (seed 7): 66 pairs at repetition 0, 89 at 0.6, 210 at 1.0.
TEST(Lookalike, CountGrowsWithRepetition) {
  const size_t none = report_for(0.0).pairs.size();
  const size_t some = report_for(0.6).pairs.size();
  const size_t all = report_for(1.0).pairs.size();
  EXPECT_LT(none, some);
  EXPECT_LT(some, all);
  EXPECT_GT(all, 2 * none);
}

// Without wear, the same place of two aisles of one template has the same layout: IoU 1 up to
// cells whose centre lies on a polygon edge, which rounding of the translation may flip
// (measured ≥ 0.997, seed 7).
TEST(Lookalike, SamePlaceOfRepeatedAislesMatchesExactlyWithoutWear) {
  WorldParams params;
  params.paint_wear = 0.0;
  params.missing_fraction = 0.0;
  params.partial_fraction = 0.0;
  const World world = generate_world(params, kSeed);
  const LookalikeReport r = find_lookalikes(world, LookalikeParams{});
  std::map<std::pair<int, int>, double> iou;
  for (const LookalikePair& pair : r.pairs) {
    iou[{pair.a, pair.b}] = pair.iou;
  }
  int expected = 0;
  for (size_t a = 0; a < r.places.size(); ++a) {
    for (size_t b = a + 1; b < r.places.size(); ++b) {
      const Aisle& aa = world.aisles[r.places[a].aisle];
      const Aisle& ab = world.aisles[r.places[b].aisle];
      if (aa.connector || ab.connector || aa.id == ab.id || aa.template_id != ab.template_id ||
          r.places[a].painted_cells < LookalikeParams{}.min_painted_cells ||
          (r.places[a].centre - r.places[b].centre).norm() <= 20.0) {
        continue;
      }
      if ((r.places[a].centre - aa.start - (r.places[b].centre - ab.start)).norm() > 1e-9) {
        continue;
      }
      ++expected;
      const std::pair<int, int> key(static_cast<int>(a), static_cast<int>(b));
      ASSERT_EQ(iou.count(key), 1u) << a << " " << b;
      EXPECT_GE(iou[key], 0.99);
    }
  }
  EXPECT_GT(expected, 50);
}

TEST(Lookalike, BadParametersAreRejectedNamingTheKey) {
  LookalikeParams params;
  params.min_iou = 1.5;
  params.cell_m = 0.0;
  const std::vector<std::string> errors = validate_lookalike_params(params);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("cell_m:", 0), 0u) << errors[0];
  EXPECT_EQ(errors[1].rfind("min_iou:", 0), 0u) << errors[1];
  EXPECT_THROW(find_lookalikes(World{}, params), std::invalid_argument);
}

}  // namespace
}  // namespace avm::sim
