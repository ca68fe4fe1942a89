#pragma once
/// One Cspace group's grid (DESIGN.md §3): axis 0 is the parameter t in [0, 1] along the preceding group's
/// path (or a joint, for a group without a parameter), the other axes the group's own 1 to 3 joints. Cells
/// are classified free or forbidden by a caller-supplied test at their centres; a Euclidean distance
/// transform of the forbidden map gives each cell's clearance in cells.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/zeroed_array.h"

namespace anthroplan {

struct GridAxis {
  double lo = 0.0, hi = 1.0;  ///< the axis' range (rad, m, or the unitless parameter)
  int cells = 32;             ///< cells along the axis (>= 1)
};

/// "Is the configuration at this Cspace point forbidden?" Must be thread-safe and deterministic.
using CellTest = std::function<bool(const std::vector<double>& point)>;

/// What a block test proved of a box of Cspace: every point free, every point forbidden, or neither.
enum class BlockVerdict : uint8_t { unknown, free, forbidden };

/// "Is every point of this box certainly free, or certainly forbidden?" The box is centred on `centre` (a
/// cell's point) with half-widths `half_extent` per axis. Must be conservative (free or forbidden only when
/// the cell test would say so at every point of the box), thread-safe and deterministic; unknown costs
/// nothing but speed.
using BlockTest =
    std::function<BlockVerdict(const std::vector<double>& centre, const std::vector<double>& half_extent)>;

class CspaceGrid {
 public:
  /// @pre 1 <= axes.size() <= 4, every axis with cells >= 1 and lo < hi.
  explicit CspaceGrid(std::vector<GridAxis> axes);

  int dims() const { return static_cast<int>(axes_.size()); }
  const std::vector<GridAxis>& axes() const { return axes_; }
  int64_t cell_count() const { return count_; }
  int64_t stride(int axis) const { return stride_[axis]; }
  /// Coordinates (cell indices) of a cell, and back. Axis 0 varies slowest; the last axis fastest.
  std::vector<int> coords(int64_t cell) const;
  /// The same without allocating (entries past dims() are 0), for the searches' inner loops.
  std::array<int, 4> coords4(int64_t cell) const {
    std::array<int, 4> c{0, 0, 0, 0};
    for (int a = 0; a < dims(); ++a) {
      c[a] = static_cast<int>(cell / stride_[a]);
      cell %= stride_[a];
    }
    return c;
  }
  int64_t index(const std::vector<int>& coords) const;
  /// The point that represents a cell: its centre, or the point pinned to it.
  std::vector<double> centre(int64_t cell) const;
  /// The same into `point` (no allocation once it has the size).
  void centre(int64_t cell, std::vector<double>& point) const;
  /// Makes `point` represent its cell (classification and paths use it instead of the centre): the start
  /// and goal of a search, which are known and need not lie on a cell centre. @pre nothing classified yet.
  void pin(const std::vector<double>& point);
  /// The cell holding a Cspace point (clamped into the grid).
  int64_t cell_of(const std::vector<double>& point) const;
  /// The cell whose representing point (centre() of it) is exactly `point`, or -1: what a cell test was
  /// asked about, when it was asked about a cell. No allocation.
  int64_t represented_cell(const std::vector<double>& point) const;

  /// Classifies every cell (the paper's full slices) on `threads` threads (0: all cores); the same map at any
  /// thread count. With `block_test`, each block of up to 8 cells per axis (of kMinBlockCells or more) is
  /// first offered to it whole; a block it does not settle is tested cell by cell. So open space and the
  /// depths of obstacles are settled without testing each cell; the map is the same as without it. Returns
  /// the number of cells classified.
  int64_t classify_all(const CellTest& forbidden, int threads, const BlockTest& block_test = nullptr);
  /// Smaller blocks (at the grid's edges) are tested cell by cell: a block test costs about two cell tests.
  static constexpr int64_t kMinBlockCells = 32;
  /// Classifies one cell now if it is not yet known (lazy evaluation); returns whether it is forbidden.
  bool forbidden(int64_t cell, const CellTest& test);
  /// 0 unknown, 1 free, 2 forbidden.
  uint8_t state(int64_t cell) const { return state_[cell]; }
  int64_t classified() const { return classified_; }
  /// Tests made so far: cell tests and block tests.
  int64_t cell_tests() const { return cell_tests_; }
  int64_t block_tests() const { return block_tests_; }
  double free_fraction() const;

  /// Exact Euclidean distance transform (in cells) from every cell to the nearest forbidden cell, over a
  /// fully classified grid; cells beyond the grid count as free. @pre classify_all was called.
  void compute_distance_transform();
  /// Squared distance (cells^2) to the nearest forbidden cell; 0 for a forbidden cell.
  double clearance_sq(int64_t cell) const { return edt_sq_[cell]; }
  bool has_distance_transform() const { return !edt_sq_.empty(); }

 private:
  std::vector<GridAxis> axes_;
  std::vector<int64_t> stride_;
  int64_t count_ = 1;
  ZeroedArray<uint8_t> state_;  // a search that classifies few cells touches few pages of a large grid
  int64_t classified_ = 0, free_ = 0;
  int64_t cell_tests_ = 0, block_tests_ = 0;
  struct Counts { int64_t cells = 0, free = 0, cell_tests = 0, block_tests = 0; };
  void classify_block(const std::vector<int>& lo, const std::vector<int>& hi, const CellTest& test,
                      const BlockTest& block_test, Counts& counts);
  std::vector<double> edt_sq_;
  std::vector<std::pair<int64_t, std::vector<double>>> pins_;
};

}  // namespace anthroplan
