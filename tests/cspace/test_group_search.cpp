// The basic algorithm on constructed Cspaces with known answers.
#include <gtest/gtest.h>

#include <mutex>

#include <atomic>
#include <cmath>

#include "core/rng.h"
#include "cspace/group_search.h"

namespace anthroplan {
namespace {

/// A 2-D Cspace over [0,1] x [0,1]: a wall at t in [0.45, 0.55] with a gap at q in [gap_lo, gap_hi].
CellTest wall_with_gap(double gap_lo, double gap_hi) {
  return [=](const std::vector<double>& p) { return p[0] > 0.45 && p[0] < 0.55 && !(p[1] > gap_lo && p[1] < gap_hi); };
}

CspaceGrid grid2(int n) { return CspaceGrid({{0, 1, n}, {0, 1, n}}); }

/// Every segment of the path stays in admissible cells: sample it finely and test the map.
void expect_path_free(const CspaceGrid& grid, const GroupSearchResult& r, const CellTest& test) {
  ASSERT_TRUE(r.found) << r.failure;
  for (size_t i = 1; i < r.path.size(); ++i)
    for (int k = 0; k <= 50; ++k) {
      std::vector<double> p(grid.dims());
      for (int a = 0; a < grid.dims(); ++a) p[a] = r.path[i - 1][a] + (r.path[i][a] - r.path[i - 1][a]) * k / 50.0;
      EXPECT_FALSE(test(grid.centre(grid.cell_of(p)))) << "segment " << i;
    }
}

TEST(CspaceGrid, RepresentedCellIsTheCellWhosePointWasGiven) {
  CspaceGrid grid({{-0.1, 1.1, 7}, {-1.0, 2.0, 5}, {0.0, 3.0, 4}});
  const std::vector<double> start{0.0, 0.3, 1.9};
  grid.pin(start);
  const int64_t pinned = grid.cell_of(start);
  for (int64_t c = 0; c < grid.cell_count(); ++c) EXPECT_EQ(grid.represented_cell(grid.centre(c)), c);
  EXPECT_EQ(grid.represented_cell(start), pinned);
  // The centre of the pinned cell (represented by the pinned point now), a point between centres, a point
  // of the wrong size: no cell.
  const CspaceGrid unpinned(grid.axes());
  EXPECT_EQ(grid.represented_cell(unpinned.centre(pinned)), -1);
  std::vector<double> off = grid.centre(3);
  off[2] += 1e-9;
  EXPECT_EQ(grid.represented_cell(off), -1);
  EXPECT_EQ(grid.represented_cell({0.5, 0.5}), -1);
}

TEST(GroupSearch, RegionSearchFindsThePathThroughTheGap) {
  const CellTest test = wall_with_gap(0.6, 0.8);
  CspaceGrid grid = grid2(40);
  const GroupSearchResult r = search_group(grid, {0.1, 0.1}, {0.9, 0.1}, test, {});
  expect_path_free(grid, r, test);
  EXPECT_EQ(r.clearance_cells_used, 2);
  EXPECT_GT(r.regions, 1);
  EXPECT_GE(r.region_sequence.size(), 2u);
  bool through_gap = false;  // some point of some segment lies in the gap
  for (size_t i = 1; i < r.path.size(); ++i)
    for (int k = 0; k <= 20; ++k) {
      const double t = r.path[i - 1][0] + (r.path[i][0] - r.path[i - 1][0]) * k / 20.0;
      const double q = r.path[i - 1][1] + (r.path[i][1] - r.path[i - 1][1]) * k / 20.0;
      through_gap = through_gap || (t > 0.45 && t < 0.55 && q > 0.6 && q < 0.8);
    }
  EXPECT_TRUE(through_gap);
  EXPECT_EQ(r.path.front(), (std::vector<double>{0.1, 0.1}));
  EXPECT_EQ(r.path.back(), (std::vector<double>{0.9, 0.1}));
}

TEST(GroupSearch, PathKeepsToTheCentreOfTheGap) {
  CspaceGrid grid = grid2(60);
  const GroupSearchResult r = search_group(grid, {0.1, 0.5}, {0.9, 0.5}, wall_with_gap(0.4, 0.8), {});
  ASSERT_TRUE(r.found);
  int in_band = 0;
  for (size_t i = 1; i < r.path.size(); ++i)
    for (int k = 0; k <= 20; ++k) {
      const double t = r.path[i - 1][0] + (r.path[i][0] - r.path[i - 1][0]) * k / 20.0;
      const double q = r.path[i - 1][1] + (r.path[i][1] - r.path[i - 1][1]) * k / 20.0;
      if (t > 0.46 && t < 0.54) {
        ++in_band;
        EXPECT_NEAR(q, 0.6, 0.06);  // the gap spans q in (0.4, 0.8)
      }
    }
  EXPECT_GT(in_band, 0);
}

TEST(GroupSearch, ClearanceIsRelaxedWhenTheGapIsNarrowAndTheResultSaysSo) {
  CspaceGrid grid = grid2(40);  // cells of 0.025: a gap of 0.1 holds 3-4 cells
  GroupSearchSettings s;
  s.clearance_cells = 4;
  const GroupSearchResult r = search_group(grid, {0.1, 0.1}, {0.9, 0.1}, wall_with_gap(0.6, 0.7), s);
  ASSERT_TRUE(r.found) << r.failure;
  EXPECT_LT(r.clearance_cells_used, 4);
  EXPECT_GE(r.clearance_cells_used, 0);
}

TEST(GroupSearch, ACellPathThatKeepsItsClearanceOnlyByADetourGivesWay) {
  // A block above the straight line leaves a passage two cells high below it, at the grid's edge: at
  // clearance 2 the path must go over the block (about twice as long), at clearance 1 it passes below.
  const CellTest block = [](const std::vector<double>& p) { return p[0] > 0.45 && p[0] < 0.55 && p[1] > 0.05 && p[1] < 0.6; };
  auto highest = [](const GroupSearchResult& r) {
    double q = 0;
    for (const auto& p : r.path) q = std::max(q, p[1]);
    return q;
  };
  for (auto evaluation : {GroupSearchSettings::Evaluation::eager, GroupSearchSettings::Evaluation::lazy}) {
    GroupSearchSettings s;
    s.search = GroupSearchSettings::Search::cells;
    s.evaluation = evaluation;
    s.clearance_cells = 2;
    CspaceGrid relaxed = grid2(40);
    const GroupSearchResult below = search_group(relaxed, {0.1, 0.1}, {0.9, 0.1}, block, s);
    expect_path_free(relaxed, below, block);
    EXPECT_EQ(below.clearance_cells_used, 1);
    EXPECT_LT(highest(below), 0.2);
    s.clearance_detour = 0;  // the paper's rule alone
    CspaceGrid kept = grid2(40);
    const GroupSearchResult over = search_group(kept, {0.1, 0.1}, {0.9, 0.1}, block, s);
    expect_path_free(kept, over, block);
    EXPECT_EQ(over.clearance_cells_used, 2);
    EXPECT_GT(highest(over), 0.6);
  }
}

TEST(GroupSearch, TheBoundedClearanceSearchChoosesAsTheSearchFromTheTopDownAndClassifiesNoMore) {
  // Random maps of blobs (so that clearances 0, 1 and 2 each have paths on some, detours on others). The
  // unbudgeted lazy search bounds its search at each clearance by the path one cell lower; a budget larger than
  // the grid never binds but keeps the search from the highest clearance down, unbounded: the reference.
  Rng rng(23);
  int used[3] = {0, 0, 0}, unreachable = 0;
  for (int map = 0; map < 60; ++map) {
    const int dims = 2 + map % 2, n = dims == 2 ? 40 : 16;
    std::vector<GridAxis> axes(dims, GridAxis{0, 1, n});
    CspaceGrid probe(axes);
    std::vector<char> blocked(probe.cell_count(), 0);
    const int blobs = 4 + static_cast<int>(rng.uniform() * 10);
    for (int b = 0; b < blobs; ++b) {
      std::vector<double> centre(dims);
      for (double& c : centre) c = rng.uniform();
      const double radius = 0.05 + 0.15 * rng.uniform();
      for (int64_t k = 0; k < probe.cell_count(); ++k) {
        const std::vector<double> p = probe.centre(k);
        double d2 = 0;
        for (int a = 0; a < dims; ++a) d2 += (p[a] - centre[a]) * (p[a] - centre[a]);
        if (d2 < radius * radius) blocked[k] = 1;
      }
    }
    std::vector<double> start(dims, 0.03), goal(dims, 0.97);
    blocked[probe.cell_of(start)] = blocked[probe.cell_of(goal)] = 0;
    const CellTest test = [&](const std::vector<double>& p) { return blocked[probe.cell_of(p)] != 0; };
    GroupSearchSettings s;
    s.search = GroupSearchSettings::Search::cells;
    s.evaluation = GroupSearchSettings::Evaluation::lazy;
    s.clearance_cells = 2;
    CspaceGrid bounded(axes), reference(axes);
    const GroupSearchResult r = search_group(bounded, start, goal, test, s);
    s.max_classified_cells = reference.cell_count() + 1;
    const GroupSearchResult ref = search_group(reference, start, goal, test, s);
    ASSERT_EQ(r.found, ref.found) << "map " << map;
    EXPECT_EQ(r.path, ref.path) << "map " << map;
    EXPECT_EQ(r.clearance_cells_used, ref.clearance_cells_used) << "map " << map;
    EXPECT_LE(bounded.classified(), reference.classified()) << "map " << map;
    if (!r.found) {
      ++unreachable;
      continue;
    }
    ++used[r.clearance_cells_used];
    expect_path_free(bounded, r, test);
  }
  EXPECT_GT(used[0], 0);
  EXPECT_GT(used[1], 0);
  EXPECT_GT(used[2], 0);
  EXPECT_GT(unreachable, 0);
  // A wall across a long grid whose gap keeps clearance 1 at most: the search at clearance 2 has no path, and
  // unbounded explores all the start's side can reach; bounded by the path at 1, it stops near the gap.
  const std::vector<GridAxis> axes{{0, 1, 40}, {0, 1, 240}};
  const CellTest gap = [](const std::vector<double>& p) {
    return p[0] > 0.45 && p[0] < 0.55 && !(p[1] > 0.1 && p[1] < 0.1 + 3.0 / 240);
  };
  GroupSearchSettings s;
  s.search = GroupSearchSettings::Search::cells;
  s.evaluation = GroupSearchSettings::Evaluation::lazy;
  s.clearance_cells = 2;
  CspaceGrid bounded(axes), reference(axes);
  const GroupSearchResult r = search_group(bounded, {0.1, 0.105}, {0.9, 0.105}, gap, s);
  s.max_classified_cells = reference.cell_count() + 1;
  const GroupSearchResult ref = search_group(reference, {0.1, 0.105}, {0.9, 0.105}, gap, s);
  expect_path_free(bounded, r, gap);
  EXPECT_EQ(r.clearance_cells_used, 1);
  EXPECT_EQ(r.path, ref.path);
  EXPECT_LT(2 * bounded.classified(), reference.classified()) << bounded.classified() << " against " << reference.classified();
}

TEST(GroupSearch, ALazySearchAsksOnlyTheCellsItExpands) {
  // Open space, a straight run along axis 0 at clearance 2: the search at 1 and then at 2 ask, of each cell
  // they expand on the line, the cells within 1 and 2 of it (tubes of 5 and 13 cells across). Asking the
  // neighbours they reach instead asks tubes one cell wider (948 cells here, against 464).
  CspaceGrid grid({{0, 1, 40}, {0, 1, 40}, {0, 1, 40}});
  std::atomic<int> asked{0};
  const CellTest open_space = [&](const std::vector<double>&) {
    ++asked;
    return false;
  };
  GroupSearchSettings s;
  s.search = GroupSearchSettings::Search::cells;
  s.evaluation = GroupSearchSettings::Evaluation::lazy;
  s.clearance_cells = 2;
  const GroupSearchResult r = search_group(grid, grid.centre(grid.index({0, 20, 20})), grid.centre(grid.index({39, 20, 20})), open_space, s);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.clearance_cells_used, 2);
  EXPECT_EQ(r.path.size(), 2u);  // a straight run: its ends
  EXPECT_EQ(asked.load(), grid.classified());
  EXPECT_LE(grid.classified(), 40 * 13) << "of " << grid.cell_count();
}

TEST(GroupSearch, NoGapMeansNoPathWithAReason) {
  CspaceGrid grid = grid2(30);
  const GroupSearchResult r = search_group(grid, {0.1, 0.1}, {0.9, 0.1}, wall_with_gap(2, 3), {});
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.failure.find("unreachable at 30x30"), std::string::npos) << r.failure;
}

TEST(GroupSearch, NontemporalBacksUpWhereTemporalCannot) {
  // A U-shaped trap: from the start the only way out goes back in t before going forward.
  const CellTest trap = [](const std::vector<double>& p) {
    const double t = p[0], q = p[1];
    const bool wall_ahead = t > 0.5 && t < 0.6 && q < 0.7;      // blocks forward motion below q = 0.7
    const bool roof = q > 0.4 && q < 0.5 && t > 0.2 && t < 0.6;  // blocks climbing at t in (0.2, 0.6)
    return wall_ahead || roof;
  };
  CspaceGrid grid = grid2(40);
  const GroupSearchResult back = search_group(grid, {0.4, 0.1}, {0.9, 0.1}, trap, {});
  expect_path_free(grid, back, trap);
  bool backed_up = false;
  for (size_t i = 1; i < back.path.size(); ++i) backed_up = backed_up || back.path[i][0] < back.path[i - 1][0] - 1e-12;
  EXPECT_TRUE(backed_up);
  GroupSearchSettings temporal;
  temporal.temporal = true;
  CspaceGrid grid_t = grid2(40);
  const GroupSearchResult forward = search_group(grid_t, {0.4, 0.1}, {0.9, 0.1}, trap, temporal);
  EXPECT_FALSE(forward.found);
  EXPECT_NE(forward.failure.find("no temporal path"), std::string::npos);
}

TEST(GroupSearch, EagerAndLazyCellSearchGiveTheSamePathAndLazyClassifiesFewerCells) {
  const CellTest test = wall_with_gap(0.6, 0.8);
  GroupSearchSettings s;
  s.search = GroupSearchSettings::Search::cells;
  CspaceGrid eager_grid({{0, 1, 24}, {0, 1, 24}, {-1, 1, 24}});
  const auto test3 = [&](const std::vector<double>& p) { return test({p[0], p[1]}) || (p[2] > 0.5 && p[0] > 0.3); };
  const GroupSearchResult eager = search_group(eager_grid, {0.1, 0.1, 0}, {0.9, 0.1, 0}, test3, s);
  s.evaluation = GroupSearchSettings::Evaluation::lazy;
  CspaceGrid lazy_grid({{0, 1, 24}, {0, 1, 24}, {-1, 1, 24}});
  const GroupSearchResult lazy = search_group(lazy_grid, {0.1, 0.1, 0}, {0.9, 0.1, 0}, test3, s);
  ASSERT_TRUE(eager.found);
  EXPECT_EQ(eager.path, lazy.path);
  EXPECT_EQ(eager.clearance_cells_used, lazy.clearance_cells_used);
  EXPECT_LT(lazy_grid.classified(), eager_grid.classified());
  EXPECT_EQ(eager_grid.classified(), eager_grid.cell_count());
}

/// Steps between cells along a path of cell centres (the search's points differ along one axis at a time).
int path_steps(const CspaceGrid& grid, const std::vector<std::vector<double>>& path) {
  int steps = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const auto a = grid.coords(grid.cell_of(path[i - 1])), b = grid.coords(grid.cell_of(path[i]));
    for (int k = 0; k < grid.dims(); ++k) steps += std::abs(a[k] - b[k]);
  }
  return steps;
}

/// Breadth-first distance in face steps between two cells over free cells; -1 when unreachable.
int bfs_steps(const CspaceGrid& grid, int64_t from, int64_t to, const CellTest& test) {
  std::vector<int> dist(grid.cell_count(), -1);
  std::vector<int64_t> queue{from};
  dist[from] = 0;
  for (size_t i = 0; i < queue.size(); ++i) {
    const int64_t c = queue[i];
    if (c == to) return dist[c];
    const auto x = grid.coords(c);
    for (int a = 0; a < grid.dims(); ++a)
      for (int d : {-1, 1}) {
        if (x[a] + d < 0 || x[a] + d >= grid.axes()[a].cells) continue;
        const int64_t n = c + d * grid.stride(a);
        if (dist[n] >= 0 || (n != to && test(grid.centre(n)))) continue;
        dist[n] = dist[c] + 1;
        queue.push_back(n);
      }
  }
  return -1;
}

TEST(GroupSearch, CellSearchFindsAShortestPathOrNoneOnRandomMaps) {
  Rng rng(11);
  int found = 0, unreachable = 0;
  for (int map = 0; map < 40; ++map) {
    const int dims = 2 + map % 2, n = dims == 2 ? 24 : 12;
    std::vector<GridAxis> axes(dims, GridAxis{0, 1, n});
    CspaceGrid grid(axes);
    // Random obstacles (a fixed table per map), with the start and goal cells free.
    std::vector<char> blocked(grid.cell_count());
    const double density = 0.2 + 0.2 * rng.uniform();
    for (auto& b : blocked) b = rng.uniform() < density;
    const int64_t s = static_cast<int64_t>(rng.uniform() * grid.cell_count());
    int64_t g = static_cast<int64_t>(rng.uniform() * grid.cell_count());
    if (g == s) g = (s + 1) % grid.cell_count();
    blocked[s] = blocked[g] = 0;
    const CellTest test = [&](const std::vector<double>& p) { return blocked[grid.cell_of(p)] != 0; };
    GroupSearchSettings settings;
    settings.search = GroupSearchSettings::Search::cells;
    settings.evaluation = map % 4 < 2 ? GroupSearchSettings::Evaluation::eager : GroupSearchSettings::Evaluation::lazy;
    settings.clearance_cells = 0;
    const GroupSearchResult r = search_group(grid, grid.centre(s), grid.centre(g), test, settings);
    const int shortest = bfs_steps(grid, s, g, test);
    ASSERT_EQ(r.found, shortest >= 0) << "map " << map << ": " << r.failure;
    if (!r.found) {
      ++unreachable;
      continue;
    }
    ++found;
    EXPECT_EQ(path_steps(grid, r.path), shortest) << "map " << map;
    expect_path_free(grid, r, test);
  }
  EXPECT_GT(found, 10);
  EXPECT_GT(unreachable, 3);
}

TEST(GroupSearch, AnEnclosedGoalFailsAfterClassifyingLittleMoreThanItsEnclosure) {
  // A 32^3 grid, free but for a closed shell of cells around a 3^3 pocket that holds the goal.
  CspaceGrid grid({{0, 1, 32}, {0, 1, 32}, {0, 1, 32}});
  const CellTest shell = [&](const std::vector<double>& p) {
    const auto x = grid.coords(grid.cell_of(p));
    int outside = 0, on = 0;
    for (int a = 0; a < 3; ++a) {
      outside += x[a] < 19 || x[a] > 23;
      on += x[a] == 19 || x[a] == 23;
    }
    return outside == 0 && on > 0;
  };
  GroupSearchSettings s;
  s.search = GroupSearchSettings::Search::cells;
  s.evaluation = GroupSearchSettings::Evaluation::lazy;
  const GroupSearchResult r = search_group(grid, grid.centre(grid.index({2, 2, 2})), grid.centre(grid.index({21, 21, 21})), shell, s);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.failure.find("goal region unreachable"), std::string::npos);
  // The pocket (27 cells) and its shell (98) are all the goal's side can reach; the start's side is expanded
  // no further than that, for each clearance tried.
  EXPECT_LT(grid.classified(), 1500) << "of " << grid.cell_count();
}

TEST(GroupSearch, ALazySearchWithinACellBudgetGivesUpAndSaysSo) {
  const CellTest test = wall_with_gap(0.6, 0.8);
  GroupSearchSettings s;
  s.search = GroupSearchSettings::Search::cells;
  s.evaluation = GroupSearchSettings::Evaluation::lazy;
  s.max_classified_cells = 60;
  CspaceGrid grid = grid2(40);
  const GroupSearchResult r = search_group(grid, {0.1, 0.1}, {0.9, 0.1}, test, s);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.failure.find("cell budget of 60 cells spent"), std::string::npos) << r.failure;
  EXPECT_LE(grid.classified(), 60);
  s.max_classified_cells = 1600;  // the whole grid: the budget does not bind, and the path is the unbudgeted one
  CspaceGrid again = grid2(40);
  const GroupSearchResult budgeted = search_group(again, {0.1, 0.1}, {0.9, 0.1}, test, s);
  s.max_classified_cells = 0;
  CspaceGrid free_grid = grid2(40);
  const GroupSearchResult unbudgeted = search_group(free_grid, {0.1, 0.1}, {0.9, 0.1}, test, s);
  ASSERT_TRUE(unbudgeted.found);
  EXPECT_EQ(budgeted.path, unbudgeted.path);
}

TEST(GroupSearch, ThreadCountDoesNotChangeTheResult) {
  const CellTest test = wall_with_gap(0.3, 0.5);
  std::vector<std::vector<std::vector<double>>> paths;
  for (int threads : {1, 2, 5}) {
    GroupSearchSettings s;
    s.threads = threads;
    CspaceGrid grid({{0, 1, 32}, {0, 1, 32}, {0, 1, 8}});
    const auto test3 = [&](const std::vector<double>& p) { return test({p[0], p[1]}); };
    paths.push_back(search_group(grid, {0.1, 0.1, 0.5}, {0.9, 0.9, 0.5}, test3, s).path);
  }
  EXPECT_FALSE(paths[0].empty());
  EXPECT_EQ(paths[0], paths[1]);
  EXPECT_EQ(paths[0], paths[2]);
}

TEST(CspaceGrid, BlocksSettledWholeGiveTheMapOfTheCellTests) {
  // A ball of forbidden cells in a 40 x 40 x 40 grid. The block test proves a box free when it misses the
  // ball, forbidden when it lies inside it, and nothing else: the map must be the cell tests' map, at one
  // and two threads, with start and goal pinned off their cells' centres.
  const auto r2 = [](const std::vector<double>& p) {
    return (p[0] - 0.5) * (p[0] - 0.5) + (p[1] - 0.45) * (p[1] - 0.45) + (p[2] - 0.55) * (p[2] - 0.55);
  };
  const CellTest test = [&](const std::vector<double>& p) { return r2(p) < 0.3 * 0.3; };
  int64_t proven_free = 0, proven_forbidden = 0;
  std::mutex m;
  const BlockTest block = [&](const std::vector<double>& c, const std::vector<double>& half) {
    const double reach = std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
    const double d = std::sqrt(r2(c));
    const BlockVerdict v = d - reach > 0.3 ? BlockVerdict::free : d + reach < 0.3 ? BlockVerdict::forbidden
                                                                                   : BlockVerdict::unknown;
    std::lock_guard<std::mutex> lock(m);
    proven_free += v == BlockVerdict::free;
    proven_forbidden += v == BlockVerdict::forbidden;
    return v;
  };
  const std::vector<GridAxis> axes{{0, 1, 40}, {0, 1, 40}, {0, 1, 40}};
  CspaceGrid cells(axes);
  cells.classify_all(test, 1);
  for (int threads : {1, 2}) {
    CspaceGrid blocks(axes);
    blocks.pin({0.013, 0.5, 0.5});  // inside a free block: the box grows to hold it
    blocks.pin({0.5, 0.45, 0.551});  // the ball's centre
    blocks.classify_all(test, threads, block);
    EXPECT_LT(blocks.cell_tests(), cells.cell_tests() / 2);  // the blocks settled more than half the grid
    EXPECT_EQ(blocks.free_fraction(), cells.free_fraction());
    for (int64_t c = 0; c < cells.cell_count(); ++c) ASSERT_EQ(blocks.state(c), cells.state(c)) << c;
  }
  EXPECT_GT(proven_free, 0);
  EXPECT_GT(proven_forbidden, 0);
}

TEST(CspaceGrid, DistanceTransformMatchesBruteForce) {
  CspaceGrid grid({{0, 1, 13}, {0, 1, 9}, {0, 1, 7}});
  const CellTest test = [](const std::vector<double>& p) {
    return std::fmod(p[0] * 37 + p[1] * 11 + p[2] * 5, 1.0) < 0.08;
  };
  grid.classify_all(test, 2);
  grid.compute_distance_transform();
  for (int64_t c = 0; c < grid.cell_count(); ++c) {
    const auto x = grid.coords(c);
    double best = std::numeric_limits<double>::infinity();
    for (int64_t o = 0; o < grid.cell_count(); ++o) {
      if (grid.state(o) != 2) continue;
      const auto y = grid.coords(o);
      double d = 0;
      for (int a = 0; a < 3; ++a) d += (x[a] - y[a]) * 1.0 * (x[a] - y[a]);
      best = std::min(best, d);
    }
    ASSERT_EQ(grid.clearance_sq(c), best) << c;
  }
}

TEST(CspaceGrid, IndexCoordsAndCentresRoundTrip) {
  const CspaceGrid grid({{-1, 1, 4}, {0, 2, 5}});
  for (int64_t c = 0; c < grid.cell_count(); ++c) {
    EXPECT_EQ(grid.index(grid.coords(c)), c);
    EXPECT_EQ(grid.cell_of(grid.centre(c)), c);
  }
  EXPECT_DOUBLE_EQ(grid.centre(0)[0], -0.75);
  EXPECT_DOUBLE_EQ(grid.centre(0)[1], 0.2);
  EXPECT_EQ(grid.cell_of({5, 5}), grid.cell_count() - 1);  // clamped
}

}  // namespace
}  // namespace anthroplan
