// The uniform grid: cell geometry, cell lists, and the close-pair search against the
// all-pairs baseline.
#include "fleetbed/core/uniform_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fleetbed {
namespace {

TEST(ClosePairFinder, FindsExactlyTheAllPairsResultInCanonicalOrder) {
  std::mt19937 rng(5);
  for (int count : {0, 1, 2, 10, 200}) {
    for (double cutoff : {0.5, 2.0, 7.0}) {
      for (double cell : {0.0, 0.1, 3.0}) {  // smaller than the cutoff is raised to it
        std::uniform_real_distribution<double> u(-20.0, 20.0);
        std::vector<Vec2> points;
        for (int i = 0; i < count; ++i) points.emplace_back(u(rng), u(rng));
        if (count > 3) points[3] = points[2];  // a coincident pair
        std::vector<IndexPair> grid;
        std::vector<IndexPair> all;
        ClosePairFinder pair_grid;
        pair_grid.find_pairs(points, cutoff, cell, grid);
        find_pairs_all(points, cutoff, all);
        EXPECT_EQ(grid, all) << count << " points, cutoff " << cutoff << ", cell " << cell;
        for (const IndexPair& p : grid) EXPECT_LT(p.first, p.second);
      }
    }
  }
}

TEST(ClosePairFinder, HandlesNegativeAndHugeCoordinates) {
  const std::vector<Vec2> points = {
      {-1e18, 3.0}, {-1e18 + 0.5, 3.0}, {1e18, -1e18}, {-0.1, -0.1}, {0.1, 0.1}};
  std::vector<IndexPair> grid;
  ClosePairFinder pair_grid;
  pair_grid.find_pairs(points, 1.0, 0.0, grid);
  std::vector<IndexPair> all;
  find_pairs_all(points, 1.0, all);
  EXPECT_EQ(grid, all);
  // -1e18 + 0.5 rounds to -1e18, so the first two coincide.
  EXPECT_EQ(grid, (std::vector<IndexPair>{{0, 1}, {3, 4}}));
}

TEST(ClosePairFinder, AppendsAndIsReusable) {
  ClosePairFinder pair_grid;
  std::vector<IndexPair> out = {{7, 8}};
  pair_grid.find_pairs({{0, 0}, {0.5, 0}}, 1.0, 0.0, out);
  pair_grid.find_pairs({{0, 0}, {5, 0}, {5.5, 0}}, 1.0, 0.0, out);
  EXPECT_EQ(out, (std::vector<IndexPair>{{7, 8}, {0, 1}, {1, 2}}));
}

TEST(UniformGrid, CoversTheAreaAndClampsPointsToIt) {
  const UniformGrid grid = UniformGrid::covering(Bounds{Vec2(-1.0, 2.0), Vec2(2.5, 3.0)}, 1.0);
  EXPECT_EQ(grid.columns, 4);  // ceil(3.5)
  EXPECT_EQ(grid.rows, 1);
  EXPECT_EQ(grid.cell_count(), 4u);
  EXPECT_EQ(grid.index(3, 0), 3u);
  EXPECT_EQ(grid.center(1, 0), Vec2(0.5, 2.5));
  EXPECT_EQ(grid.cell_of(Vec2(-0.5, 2.9)), std::make_pair(0, 0));
  EXPECT_EQ(grid.cell_of(Vec2(1.0, 2.0)), std::make_pair(2, 0));  // lower edges belong to the cell
  EXPECT_EQ(grid.cell_of(Vec2(-50.0, 1e30)), std::make_pair(0, 0));  // clamped
  EXPECT_EQ(grid.cell_of(Vec2(50.0, -1e30)), std::make_pair(3, 0));
  // A degenerate area still has one cell.
  const UniformGrid point = UniformGrid::covering(Bounds{Vec2(1, 1), Vec2(1, 1)}, 0.25);
  EXPECT_EQ(point.cell_count(), 1u);
}

TEST(UniformGrid, CellsOverlappingABoxAreClampedOrNone) {
  const UniformGrid grid = UniformGrid::covering(Bounds{Vec2(0, 0), Vec2(4, 3)}, 1.0);
  GridCellRange r;
  ASSERT_TRUE(grid.cells_overlapping(Bounds{Vec2(0.5, 0.5), Vec2(1.5, 0.7)}, r));
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.x1, 1);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.y1, 0);
  ASSERT_TRUE(grid.cells_overlapping(Bounds{Vec2(-1e300, 2.5), Vec2(1e300, 1e300)}, r));
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.x1, 3);
  EXPECT_EQ(r.y0, 2);
  EXPECT_EQ(r.y1, 2);
  const GridCellRange before = r;
  EXPECT_FALSE(grid.cells_overlapping(Bounds{Vec2(4.5, 0), Vec2(5, 1)}, r));    // right of it
  EXPECT_FALSE(grid.cells_overlapping(Bounds{Vec2(0, -2), Vec2(1, -0.1)}, r));  // below it
  EXPECT_EQ(r.x1, before.x1);
}

TEST(GridLists, FilesEachItemUnderItsCellsInIncreasingOrder) {
  const UniformGrid grid = UniformGrid::covering(Bounds{Vec2(0, 0), Vec2(3, 2)}, 1.0);
  const std::vector<GridCellRange> ranges = {{0, 1, 0, 0},   // item 0: cells (0, 0) and (1, 0)
                                             {1, 1, 0, 1},   // item 1: cells (1, 0) and (1, 1)
                                             {0, -1, 0, 0},  // item 2: nowhere
                                             {1, 1, 0, 0}};  // item 3: cell (1, 0)
  GridLists lists;
  for (int round = 0; round < 2; ++round) {  // a rebuild gives the same lists
    lists.build(grid, ranges);
    const auto items = [&](int x, int y) {
      const std::size_t c = grid.index(x, y);
      return std::vector<int>(lists.begin(c), lists.end(c));
    };
    EXPECT_EQ(items(0, 0), (std::vector<int>{0}));
    EXPECT_EQ(items(1, 0), (std::vector<int>{0, 1, 3}));
    EXPECT_EQ(items(1, 1), (std::vector<int>{1}));
    EXPECT_EQ(items(2, 1), (std::vector<int>{}));
  }
}

TEST(ClosePairFinder, NonFinitePointsFallBackToAllPairs) {
  const std::vector<Vec2> points = {{0, 0}, {0.5, 0}, {std::nan(""), 0}, {0.2, 0.1}};
  std::vector<IndexPair> pairs;
  ClosePairFinder finder;
  finder.find_pairs(points, 1.0, 0.0, pairs);
  EXPECT_EQ(pairs, (std::vector<IndexPair>{{0, 1}, {0, 3}, {1, 3}}));
}

}  // namespace
}  // namespace fleetbed
