#pragma once
/// The paper's basic algorithm inside one Cspace group: classify cells, keep a clearance from forbidden
/// cells, decompose the free space into regions (after Lozano-Perez: free intervals along the last axis,
/// merged across adjacent slices), search the region graph with A* from the start's region to the goal's,
/// and lead the path through the chosen regions near the centre of free space. A cell-level A* is the second
/// search (for the ablations), and the one that evaluates lazily.
#include <string>
#include <vector>

#include "cspace/cspace_grid.h"

namespace anthroplan {

struct GroupSearchSettings {
  /// The clearance variable: path cells are farther than this many cells from every forbidden cell, except
  /// within that many cells of the start and goal cells. Relaxed one cell at a time down to 0 when no path
  /// exists; the result says what was used.
  int clearance_cells = 2;
  /// Beyond the paper, cell search only: a path found at clearance c that is more than this many times as
  /// long (in cell steps) as the path at c - 1 gives way to it, one cell at a time (a detour made only to keep
  /// the distance). 0: never (the paper's rule alone: relaxed only where no path exists).
  double clearance_detour = 1.5;
  /// Temporal parameter: axis 0 (the parameter t) never decreases along the path. Nontemporal by default.
  bool temporal = false;
  enum class Search { regions, cells } search = Search::regions;
  /// eager: classify every cell first (the paper's full slices); lazy: only the cells the search expands (and,
  /// at clearance c, those within c of them)
  /// (cell search only; region search always classifies every cell). Both give the same path.
  enum class Evaluation { eager, lazy } evaluation = Evaluation::eager;
  int threads = 0;  ///< for eager classification; 0: all cores
  /// Keep the region decomposition in the result (region_of_cell, region_graph), for pictures.
  bool keep_decomposition = false;
  /// A path to stay away from (Cspace points, as GroupSearchResult::path), for backtracking to a different way:
  /// cells within `avoid_radius_cells` of it over every axis but the last (whole along the last) are not
  /// admissible, except near the start and goal cells. Empty: none.
  std::vector<std::vector<double>> avoid_path;
  int avoid_radius_cells = 4;
  /// Lazy evaluation only: the search gives up (failure "cell budget ... spent") once the grid holds this
  /// many classified cells. 0: no budget. For guesses that are cheap to abandon (the planner's lookahead).
  int64_t max_classified_cells = 0;
};

struct GroupSearchResult {
  bool found = false;
  std::vector<std::vector<double>> path;  ///< Cspace points, first the start, last the goal
  int clearance_cells_used = -1;          ///< the clearance the path keeps (after relaxation)
  int regions = 0;                        ///< regions of the decomposition (region search)
  std::vector<int> region_sequence;       ///< regions the path passes through, in order
  std::string failure;                    ///< why, when not found
  double classify_s = 0.0;                ///< eager classification and distance transform (s)
  /// With keep_decomposition, the last decomposition searched (region search only): each cell's region
  /// (-1: not admissible at the clearance used) and the region graph's edges (a < b).
  std::vector<int> region_of_cell;
  std::vector<std::pair<int, int>> region_graph;
};

/// Plans from `start` to `goal` (Cspace points, inside the grid) in `grid`, classifying cells with
/// `forbidden` as needed. Deterministic: the same inputs give the same path at any thread count.
/// `block_test`, when given, settles boxes of free or forbidden cells at once in eager classification
/// (cspace_grid.h); it changes the speed, never the result.
GroupSearchResult search_group(CspaceGrid& grid, const std::vector<double>& start, const std::vector<double>& goal,
                               const CellTest& forbidden, const GroupSearchSettings& settings,
                               const BlockTest& block_test = nullptr);

}  // namespace anthroplan
