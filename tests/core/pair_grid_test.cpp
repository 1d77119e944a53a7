// The grid pair search against the all-pairs baseline.
#include "core/pair_grid.h"

#include <gtest/gtest.h>

#include <random>

namespace fleetbed {
namespace {

TEST(PairGrid, FindsExactlyTheAllPairsResultInCanonicalOrder) {
  std::mt19937 rng(5);
  for (int count : {0, 1, 2, 10, 200}) {
    for (double cutoff : {0.5, 2.0, 7.0}) {
      for (double cell : {0.0, 0.1, 3.0}) {  // smaller than the cutoff is raised to it
        std::uniform_real_distribution<double> u(-20.0, 20.0);
        std::vector<Vec2> points;
        for (int i = 0; i < count; ++i) points.emplace_back(u(rng), u(rng));
        if (count > 3) points[3] = points[2];  // a coincident pair
        std::vector<VehiclePair> grid;
        std::vector<VehiclePair> all;
        PairGrid pair_grid;
        pair_grid.find_pairs(points, cutoff, cell, grid);
        find_pairs_all(points, cutoff, all);
        EXPECT_EQ(grid, all) << count << " points, cutoff " << cutoff << ", cell " << cell;
        for (const VehiclePair& p : grid) EXPECT_LT(p.first, p.second);
      }
    }
  }
}

TEST(PairGrid, HandlesNegativeAndHugeCoordinates) {
  const std::vector<Vec2> points = {{-1e18, 3.0}, {-1e18 + 0.5, 3.0}, {1e18, -1e18}, {-0.1, -0.1}, {0.1, 0.1}};
  std::vector<VehiclePair> grid;
  PairGrid pair_grid;
  pair_grid.find_pairs(points, 1.0, 0.0, grid);
  std::vector<VehiclePair> all;
  find_pairs_all(points, 1.0, all);
  EXPECT_EQ(grid, all);
  // -1e18 + 0.5 rounds to -1e18, so the first two coincide.
  EXPECT_EQ(grid, (std::vector<VehiclePair>{{0, 1}, {3, 4}}));
}

TEST(PairGrid, AppendsAndIsReusable) {
  PairGrid pair_grid;
  std::vector<VehiclePair> out = {{7, 8}};
  pair_grid.find_pairs({{0, 0}, {0.5, 0}}, 1.0, 0.0, out);
  pair_grid.find_pairs({{0, 0}, {5, 0}, {5.5, 0}}, 1.0, 0.0, out);
  EXPECT_EQ(out, (std::vector<VehiclePair>{{7, 8}, {0, 1}, {1, 2}}));
}

}  // namespace
}  // namespace fleetbed
