#include "cspace/group_search.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <sstream>
#include <tuple>

#include "core/zeroed_array.h"

namespace anthroplan {

namespace {

/// Which cells a path may use at clearance c.
class Admissibility {
 public:
  Admissibility(CspaceGrid& grid, const CellTest& test, bool lazy, int c, int64_t start, int64_t goal)
      : grid_(grid), test_(test), lazy_(lazy), c_(c), start_(grid.coords4(start)), goal_(grid.coords4(goal)),
        memo_(lazy ? grid.cell_count() : 0, 0) {
    // The offsets within Euclidean distance c, in lexicographic order (the order the cells are tested in).
    if (!lazy || c <= 0) return;
    const int n = grid.dims();
    std::array<int, 4> offset{0, 0, 0, 0};
    for (int a = 0; a < n; ++a) offset[a] = -c;
    while (true) {
      int64_t r2 = 0;
      for (int a = 0; a < n; ++a) r2 += static_cast<int64_t>(offset[a]) * offset[a];
      if (r2 <= static_cast<int64_t>(c) * c) ball_.push_back(offset);
      int a = n - 1;
      while (a >= 0 && ++offset[a] > c) offset[a--] = -c;
      if (a < 0) break;
    }
  }

  /// Cells beyond the budget (classified cells, 0: none) are not admissible; exhausted() says it happened.
  void set_budget(int64_t max_classified) { budget_ = max_classified; }
  bool exhausted() const { return exhausted_; }

  bool operator()(int64_t cell) {
    if (budget_ > 0 && grid_.state(cell) == 0 && grid_.classified() >= budget_) {
      exhausted_ = true;
      return false;
    }
    if (grid_.forbidden(cell, test_)) return false;
    const std::array<int, 4> x = grid_.coords4(cell);
    // Near the ends the path may come as close as the start or goal themselves.
    if (distance_sq(x, start_) <= c_ * c_ || distance_sq(x, goal_) <= c_ * c_) return true;
    if (c_ == 0) return true;
    if (!lazy_) return grid_.clearance_sq(cell) > static_cast<double>(c_) * c_;
    if (memo_[cell]) return memo_[cell] == 1;
    // No forbidden cell within Euclidean distance c (cells beyond the grid count as free), as the
    // distance transform would say. (Within a budget, a neighbour it cannot classify makes the cell
    // inadmissible, unmemoized.)
    const int n = grid_.dims();
    for (const std::array<int, 4>& offset : ball_) {
      int64_t k = 0;
      bool inside = true;
      for (int a = 0; a < n; ++a) {
        const int y = x[a] + offset[a];
        inside = inside && y >= 0 && y < grid_.axes()[a].cells;
        k += static_cast<int64_t>(y) * grid_.stride(a);
      }
      if (!inside) continue;
      if (budget_ > 0 && grid_.state(k) == 0 && grid_.classified() >= budget_) {
        exhausted_ = true;
        return false;
      }
      if (grid_.forbidden(k, test_)) {
        memo_[cell] = 2;
        return false;
      }
    }
    memo_[cell] = 1;
    return true;
  }

 private:
  static int64_t distance_sq(const std::array<int, 4>& a, const std::array<int, 4>& b) {
    int64_t s = 0;
    for (size_t i = 0; i < a.size(); ++i) s += static_cast<int64_t>(a[i] - b[i]) * (a[i] - b[i]);
    return s;
  }
  CspaceGrid& grid_;
  const CellTest& test_;
  bool lazy_;
  int c_;
  std::array<int, 4> start_, goal_;
  std::vector<uint8_t> memo_;
  std::vector<std::array<int, 4>> ball_;  // lazy, c > 0: the offsets of the cells within distance c
  int64_t budget_ = 0;
  bool exhausted_ = false;
};

/// Face neighbours of a cell (2 per axis), in a fixed order. `temporal` +1 keeps axis 0 from decreasing
/// (a forward step), -1 from increasing (a step back along a forward path); 0 allows both.
void neighbours(const CspaceGrid& grid, int64_t cell, int temporal, std::vector<int64_t>& out) {
  out.clear();
  const std::array<int, 4> x = grid.coords4(cell);
  for (int a = 0; a < grid.dims(); ++a) {
    if (x[a] > 0 && !(temporal > 0 && a == 0)) out.push_back(cell - grid.stride(a));
    if (x[a] + 1 < grid.axes()[a].cells && !(temporal < 0 && a == 0)) out.push_back(cell + grid.stride(a));
  }
}

/// Bidirectional A* over cells: one search from the start towards the goal, one from the goal back towards
/// the start, each step expanding the side with the smaller open list (so that a side enclosed in a small
/// component runs dry, and the search fails, after classifying little more than that component).
/// `allowed` says which cells may be entered (the start and goal always may); `step_cost` the cost of
/// entering a cell (>= 1). Heuristics: Manhattan distance in cells to the other end (consistent with costs
/// >= 1). Returns a least-cost path (stopping when either side's least f reaches the best meeting cost); ties
/// broken by f, then depth, then cell index, so the path is deterministic. With `bound`, it stops early,
/// returning no path, once every path is proven to cost more than that: each side's least f is a lower bound
/// of every path not met yet (consistent heuristics), so a search whose least cost is within the bound runs
/// exactly as without it and returns the same path.
/// With `allowed_on_expansion`, a cell is asked whether it may be entered when it comes first in its side's
/// open list (or when the two sides meet in it), not when it is reached: a cell the search reaches but never
/// expands is never asked (the lazy search classifies about half the cells along a straight run: at
/// clearance c a cell asks for the cells within c of it, and the reached neighbours of the path's cells lie one
/// cell farther out). The path is a least-cost one all the same; which of several is found may differ.
template <class Allowed, class StepCost>
std::vector<int64_t> cell_astar(const CspaceGrid& grid, int64_t start, int64_t goal, bool temporal, Allowed allowed,
                                StepCost step_cost, double bound = std::numeric_limits<double>::infinity(),
                                bool allowed_on_expansion = false) {
  if (start == goal) return {start};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // A cell's cost from a side's end is kept as its bits xor those of +inf, so that the zero bits of a fresh
  // array read as +inf (not reached) and the array need not be filled (core/zeroed_array.h).
  static constexpr uint64_t kInfBits = std::bit_cast<uint64_t>(std::numeric_limits<double>::infinity());
  struct Side {
    std::vector<int> target;
    ZeroedArray<uint64_t>& g_bits;  // per cell: cost from this side's end, xor kInfBits
    ZeroedArray<int64_t>& parent;   // per reached cell
    std::vector<int64_t> touched;   // cells whose g was set (reset to +inf when the search ends)
    using Entry = std::tuple<double, double, int64_t>;  // f, -g (prefer deeper), cell
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    int direction;  // +1 forward, -1 backward (for the temporal constraint)
    double g(int64_t c) const { return std::bit_cast<double>(g_bits[c] ^ kInfBits); }
    void set(int64_t c, double gc, int64_t from) {
      if (g_bits[c] == 0) touched.push_back(c);
      g_bits[c] = std::bit_cast<uint64_t>(gc) ^ kInfBits;
      parent[c] = from;
    }
  };
  auto h = [&](const Side& side, int64_t c) {
    const std::array<int, 4> x = grid.coords4(c);
    double sum = 0;
    for (int a = 0; a < grid.dims(); ++a) sum += std::abs(x[a] - side.target[a]);
    return sum;
  };
  // The per-cell arrays are this thread's, reused from search to search and left all +inf after each: a
  // search touches few of a large grid's cells, and filling fresh arrays would cost more than the search.
  thread_local ZeroedArray<uint64_t> g_fwd, g_bwd;
  thread_local ZeroedArray<int64_t> parent_fwd, parent_bwd;
  const size_t n = static_cast<size_t>(grid.cell_count());
  for (auto* g : {&g_fwd, &g_bwd})
    if (g->size() < n) g->grow(n);
  for (auto* p : {&parent_fwd, &parent_bwd})
    if (p->size() < n) p->grow(n);
  Side fwd{grid.coords(goal), g_fwd, parent_fwd, {}, {}, +1};
  Side bwd{grid.coords(start), g_bwd, parent_bwd, {}, {}, -1};
  struct Reset {
    Side& a;
    Side& b;
    ~Reset() {
      for (Side* side : {&a, &b})
        for (int64_t c : side->touched) side->g_bits[c] = 0;
    }
  } reset{fwd, bwd};
  fwd.set(start, 0, -1);
  fwd.open.emplace(h(fwd, start), 0.0, start);
  bwd.set(goal, 0, -1);
  bwd.open.emplace(h(bwd, goal), 0.0, goal);
  double best = kInf;
  int64_t meet = -1;
  std::vector<int64_t> nb;
  auto may_enter = [&](int64_t m) { return m == start || m == goal || allowed(m); };
  auto top_f = [&](Side& side) {  // least f among live entries (stale ones dropped, and those not allowed)
    while (!side.open.empty()) {
      const auto [f, neg_g, c] = side.open.top();
      if (-neg_g <= side.g(c) && (!allowed_on_expansion || may_enter(c))) return f;
      side.open.pop();
    }
    return kInf;
  };
  while (true) {
    const double ff = top_f(fwd), fb = top_f(bwd);
    if (ff == kInf || fb == kInf || std::max(ff, fb) >= best) break;
    if (best > bound && std::max(ff, fb) > bound) return {};
    Side& side = fwd.open.size() <= bwd.open.size() ? fwd : bwd;
    Side& other = &side == &fwd ? bwd : fwd;
    const auto [f, neg_g, c] = side.open.top();
    side.open.pop();
    const double gc = -neg_g;
    neighbours(grid, c, temporal ? side.direction : 0, nb);
    for (int64_t m : nb) {
      // The cell entered along the forward path: m going forward, c going backward.
      if (!allowed_on_expansion && !may_enter(m)) continue;
      const double gm = gc + step_cost(side.direction > 0 ? m : c);
      if (gm >= side.g(m)) continue;
      side.set(m, gm, c);
      side.open.emplace(gm + h(side, m), -gm, m);
      if (const double gr = other.g(m); gr < kInf && gm + gr < best && (!allowed_on_expansion || may_enter(m))) {
        best = gm + gr;
        meet = m;
      }
    }
  }
  if (meet < 0 || best > bound) return {};
  std::vector<int64_t> path{meet};
  while (path.back() != start) path.push_back(fwd.parent[path.back()]);
  std::reverse(path.begin(), path.end());
  while (path.back() != goal) path.push_back(bwd.parent[path.back()]);
  return path;
}

/// Regions after Lozano-Perez: maximal runs of admissible cells along the last axis (intervals), merged
/// with their neighbour in the next slice along axis 0 when the two see only each other and overlap over at
/// least half of the longer one (so that a narrow neck starts a region of its own).
struct Regions {
  std::vector<int> of_cell;                    // region per cell, -1 for inadmissible
  int count = 0;
  std::vector<std::vector<int>> adjacent;      // region graph, sorted
  std::vector<std::vector<double>> centroid;   // per region, in cell units
};

int find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

template <class Allowed>
Regions decompose(const CspaceGrid& grid, Allowed allowed) {
  const int n = grid.dims();
  const int last = n - 1;
  const int64_t cells = grid.cell_count();
  std::vector<int> interval(cells, -1);
  std::vector<std::pair<int, int>> span;  // per interval: first and last cell index along the last axis
  int intervals = 0;
  for (int64_t c = 0; c < cells; ++c) {
    if (!allowed(c)) continue;
    const int along = grid.coords4(c)[last];
    const bool continues = along > 0 && interval[c - 1] >= 0;
    interval[c] = continues ? interval[c - 1] : intervals++;
    if (!continues) span.emplace_back(along, along);
    span[interval[c]].second = along;
  }
  // Interval adjacency across each non-last axis (face neighbours).
  std::vector<std::vector<std::vector<int>>> across(n, std::vector<std::vector<int>>(intervals));  // [axis][interval] -> +1 side
  std::vector<std::vector<std::vector<int>>> back(n, std::vector<std::vector<int>>(intervals));
  for (int64_t c = 0; c < cells; ++c) {
    if (interval[c] < 0) continue;
    const std::array<int, 4> x = grid.coords4(c);
    for (int a = 0; a < last; ++a) {
      if (x[a] + 1 >= grid.axes()[a].cells) continue;
      const int o = interval[c + grid.stride(a)];
      if (o < 0) continue;
      auto& f = across[a][interval[c]];
      if (f.empty() || f.back() != o) f.push_back(o);
      auto& b = back[a][o];
      if (b.empty() || b.back() != interval[c]) b.push_back(interval[c]);
    }
  }
  std::vector<int> parent(intervals);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < intervals && n > 1; ++i) {
    auto& f = across[0][i];
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
  }
  for (int i = 0; i < intervals && n > 1; ++i) {
    auto& b = back[0][i];
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
  }
  for (int i = 0; i < intervals && n > 1; ++i) {
    if (across[0][i].size() != 1 || back[0][across[0][i][0]].size() != 1) continue;
    const int o = across[0][i][0];
    const int overlap = std::min(span[i].second, span[o].second) - std::max(span[i].first, span[o].first) + 1;
    const int longer = std::max(span[i].second - span[i].first, span[o].second - span[o].first) + 1;
    if (2 * overlap >= longer) parent[find(parent, o)] = find(parent, i);
  }
  Regions r;
  std::map<int, int> id;
  std::vector<int> region_of_interval(intervals);
  for (int i = 0; i < intervals; ++i) {
    const int root = find(parent, i);
    auto it = id.emplace(root, static_cast<int>(id.size())).first;
    region_of_interval[i] = it->second;
  }
  r.count = static_cast<int>(id.size());
  r.of_cell.assign(cells, -1);
  r.adjacent.assign(r.count, {});
  r.centroid.assign(r.count, std::vector<double>(n, 0.0));
  std::vector<int64_t> size(r.count, 0);
  for (int64_t c = 0; c < cells; ++c) {
    if (interval[c] < 0) continue;
    const int reg = region_of_interval[interval[c]];
    r.of_cell[c] = reg;
    const std::array<int, 4> x = grid.coords4(c);
    for (int a = 0; a < n; ++a) r.centroid[reg][a] += x[a];
    ++size[reg];
  }
  for (int k = 0; k < r.count; ++k)
    for (int a = 0; a < n; ++a) r.centroid[k][a] /= static_cast<double>(size[k]);
  for (int a = 0; a < last; ++a)
    for (int i = 0; i < intervals; ++i)
      for (int o : across[a][i]) {
        const int ri = region_of_interval[i], ro = region_of_interval[o];
        if (ri == ro) continue;
        r.adjacent[ri].push_back(ro);
        r.adjacent[ro].push_back(ri);
      }
  for (auto& adj : r.adjacent) {
    std::sort(adj.begin(), adj.end());
    adj.erase(std::unique(adj.begin(), adj.end()), adj.end());
  }
  return r;
}

/// A* over the region graph between region centroids (Euclidean, cell units).
std::vector<int> region_astar(const Regions& r, int from, int to) {
  auto dist = [&](int a, int b) {
    double s = 0;
    for (size_t k = 0; k < r.centroid[a].size(); ++k) s += std::pow(r.centroid[a][k] - r.centroid[b][k], 2);
    return std::sqrt(s);
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::vector<double> best(r.count, std::numeric_limits<double>::infinity());
  std::vector<int> parent(r.count, -1);
  best[from] = 0;
  open.emplace(dist(from, to), from);
  while (!open.empty()) {
    const auto [f, k] = open.top();
    open.pop();
    if (k == to) {
      std::vector<int> seq{to};
      while (seq.back() != from) seq.push_back(parent[seq.back()]);
      std::reverse(seq.begin(), seq.end());
      return seq;
    }
    if (f - dist(k, to) > best[k] + 1e-12) continue;
    for (int n : r.adjacent[k]) {
      const double g = best[k] + dist(k, n);
      if (g < best[n] - 1e-12) {
        best[n] = g;
        parent[n] = k;
        open.emplace(g + dist(n, to), n);
      }
    }
  }
  return {};
}

/// Cell centres of a cell path, with the exact start and goal at its ends and straight runs collapsed.
std::vector<std::vector<double>> to_points(const CspaceGrid& grid, const std::vector<int64_t>& cells,
                                           const std::vector<double>& start, const std::vector<double>& goal) {
  // The start and goal cells are pinned to the start and goal themselves.
  std::vector<std::vector<double>> pts;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i > 0 && i + 1 < cells.size() && cells[i] - cells[i - 1] == cells[i + 1] - cells[i]) continue;
    pts.push_back(grid.centre(cells[i]));
  }
  if (pts.size() < 2) pts.resize(2);
  pts.front() = start;
  pts.back() = goal;
  return pts;
}

}  // namespace

GroupSearchResult search_group(CspaceGrid& grid, const std::vector<double>& start, const std::vector<double>& goal,
                               const CellTest& forbidden, const GroupSearchSettings& settings,
                               const BlockTest& block_test) {
  GroupSearchResult result;
  const bool lazy = settings.evaluation == GroupSearchSettings::Evaluation::lazy &&
                    settings.search == GroupSearchSettings::Search::cells;
  const bool temporal = settings.temporal && grid.dims() > 1;
  const int64_t s = grid.cell_of(start), g = grid.cell_of(goal);
  grid.pin(start);
  grid.pin(goal);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  if (!lazy) {
    grid.classify_all(forbidden, settings.threads, block_test);
    grid.compute_distance_transform();
  }
  result.classify_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::ostringstream res;
  for (int a = 0; a < grid.dims(); ++a) res << (a ? "x" : "") << grid.axes()[a].cells;
  if (grid.forbidden(s, forbidden)) {
    result.failure = "start cell forbidden at " + res.str();
    return result;
  }
  if (grid.forbidden(g, forbidden)) {
    result.failure = "goal cell forbidden at " + res.str();
    return result;
  }
  // The tube around the path to avoid: its polyline sampled at half a cell, cells within the radius marked.
  std::vector<char> avoided;
  if (!settings.avoid_path.empty()) {
    avoided.assign(grid.cell_count(), 0);
    const int r = std::max(0, settings.avoid_radius_cells);
    const int n = grid.dims();
    auto cell_coords = [&](const std::vector<double>& p) { return grid.coords(grid.cell_of(p)); };
    const std::vector<int> cs = grid.coords(s), cg = grid.coords(g);
    // Distance over the axes but the last: the tube is a neighbourhood of the path's projection, whole along
    // the last axis, so that the path cannot come back into it by turning that one joint (a base's yaw).
    const int m = std::max(1, n - 1);
    auto near = [&](const std::vector<int>& x, const std::vector<int>& y) {
      int64_t d = 0;
      for (int a = 0; a < m; ++a) d += static_cast<int64_t>(x[a] - y[a]) * (x[a] - y[a]);
      return d <= static_cast<int64_t>(r) * r;
    };
    auto mark = [&](const std::vector<int>& centre) {
      std::vector<int> offset(n, -r), y(n);
      if (n > 1) offset[n - 1] = -centre[n - 1];
      while (true) {
        bool inside = true;
        for (int a = 0; a < n; ++a) {
          y[a] = centre[a] + offset[a];
          inside = inside && y[a] >= 0 && y[a] < grid.axes()[a].cells;
        }
        if (inside && near(y, centre) && !near(y, cs) && !near(y, cg)) avoided[grid.index(y)] = 1;
        int a = n - 1;
        while (a >= 0 && ++offset[a] > (a == n - 1 && n > 1 ? grid.axes()[a].cells - 1 - centre[a] : r))
          offset[a] = a == n - 1 && n > 1 ? -centre[a] : -r, --a;
        if (a < 0) break;
      }
    };
    const auto& path = settings.avoid_path;
    for (size_t i = 0; i < path.size(); ++i) {
      mark(cell_coords(path[i]));
      if (i + 1 == path.size()) break;
      double cells_apart = 0;  // the segment's length in cells (max over axes)
      for (int a = 0; a < n; ++a) {
        const double w = (grid.axes()[a].hi - grid.axes()[a].lo) / grid.axes()[a].cells;
        cells_apart = std::max(cells_apart, std::abs(path[i + 1][a] - path[i][a]) / w);
      }
      const int pieces = static_cast<int>(std::ceil(2 * cells_apart));
      for (int k = 1; k < pieces; ++k) {
        std::vector<double> p(n);
        for (int a = 0; a < n; ++a) p[a] = path[i][a] + (path[i + 1][a] - path[i][a]) * k / pieces;
        mark(cell_coords(p));
      }
    }
  }
  // One search at clearance c: the cells of its path (empty: none), and the regions it searched.
  struct AtClearance {
    std::vector<int64_t> cells;
    int regions = 0;
    std::vector<int> region_of_cell, region_sequence;
    std::vector<std::pair<int, int>> region_graph;
    bool exhausted = false;
  };
  const bool cell_search = settings.search == GroupSearchSettings::Search::cells || temporal;
  // One search at clearance c (the cell search: with paths of more than `bound` steps left out).
  auto search_at = [&](int c, double bound = std::numeric_limits<double>::infinity()) {
    AtClearance out;
    Admissibility admissible_at_clearance(grid, forbidden, lazy, c, s, g);
    if (lazy) admissible_at_clearance.set_budget(settings.max_classified_cells);
    auto admissible = [&](int64_t cell) { return (avoided.empty() || !avoided[cell]) && admissible_at_clearance(cell); };
    std::vector<int64_t>& cells = out.cells;
    if (cell_search) {
      cells = cell_astar(grid, s, g, temporal, [&](int64_t n) { return admissible(n); }, [](int64_t) { return 1.0; },
                         bound, true);
    } else {
      std::vector<char> ok(grid.cell_count());
      for (int64_t k = 0; k < grid.cell_count(); ++k) ok[k] = admissible(k);
      const Regions regions = decompose(grid, [&](int64_t k) { return ok[k] != 0; });
      out.regions = regions.count;
      if (settings.keep_decomposition) {
        out.region_of_cell = regions.of_cell;
        out.region_graph.clear();
        for (int a = 0; a < regions.count; ++a)
          for (int b : regions.adjacent[a])
            if (a < b) out.region_graph.emplace_back(a, b);
      }
      const int rs = regions.of_cell[s], rg = regions.of_cell[g];
      const std::vector<int> seq = region_astar(regions, rs, rg);
      if (!seq.empty()) {
        // Through the centre of each region between the start's and the goal's: its cell farthest from
        // forbidden cells (ties: nearest its centroid), joined by cell A* inside the chosen regions.
        std::vector<char> chosen(regions.count, 0);
        for (int k : seq) chosen[k] = 1;
        std::vector<int64_t> centre(regions.count, -1);
        std::vector<double> centre_key(regions.count, -1.0);
        for (int64_t k = 0; k < grid.cell_count(); ++k) {
          const int reg = regions.of_cell[k];
          if (reg < 0 || !chosen[reg]) continue;
          const std::array<int, 4> x = grid.coords4(k);
          double off = 0;
          for (int a = 0; a < grid.dims(); ++a) off += std::pow(x[a] - regions.centroid[reg][a], 2);
          const double key = grid.clearance_sq(k) * 1e6 - off;  // clearance first, then nearness
          if (key > centre_key[reg]) {
            centre_key[reg] = key;
            centre[reg] = k;
          }
        }
        std::vector<int64_t> waypoints{s};
        for (size_t i = 1; i + 1 < seq.size(); ++i) waypoints.push_back(centre[seq[i]]);
        waypoints.push_back(g);
        auto inside = [&](int64_t n) { return regions.of_cell[n] >= 0 && chosen[regions.of_cell[n]]; };
        auto cost = [&](int64_t n) { return 1.0 + 4.0 / (1.0 + std::sqrt(grid.clearance_sq(n))); };
        cells = {s};
        for (size_t i = 1; i < waypoints.size(); ++i) {
          const std::vector<int64_t> leg = cell_astar(grid, waypoints[i - 1], waypoints[i], false, inside, cost);
          if (leg.empty()) {
            cells.clear();
            break;
          }
          cells.insert(cells.end(), leg.begin() + 1, leg.end());
        }
        out.region_sequence = seq;
      }
    }
    out.exhausted = admissible_at_clearance.exhausted();
    return out;
  };
  // The result says what the search it reports (found or last) decomposed.
  auto report_regions = [&](AtClearance& at) {
    result.regions = at.regions;
    result.region_sequence = std::move(at.region_sequence);
    if (settings.keep_decomposition) {
      result.region_of_cell = std::move(at.region_of_cell);
      result.region_graph = std::move(at.region_graph);
    }
  };
  auto found_at = [&](AtClearance& at, int c) {
    result.found = true;
    result.clearance_cells_used = c;
    result.path = to_points(grid, at.cells, start, goal);
    report_regions(at);
    return result;
  };
  const bool budgeted = lazy && settings.max_classified_cells > 0;
  if (cell_search && settings.clearance_detour > 0 && !budgeted) {
    // The same choice as the loop below makes (searching from the highest clearance down, then giving way to
    // a path at one cell less while the one kept is a detour), in fewer cells: clearance c is kept when it has
    // a path and c - 1 has none or one that many times as short, so the search at c - 1 comes first and the
    // search at c, bounded, stops where every path left is that long. A clearance that has no path at all (a
    // wall of forbidden cells) is then found out before its search has explored every cell it can reach.
    // Paths at clearance c use only cells free at 0, so without a path at 0 there is none at all.
    const double detour = settings.clearance_detour;
    std::vector<AtClearance> exact(static_cast<size_t>(std::max(0, settings.clearance_cells)) + 1);
    std::vector<char> searched(exact.size(), 0);
    auto exact_at = [&](int c) -> AtClearance& {
      if (!searched[c]) {
        exact[c] = search_at(c);
        searched[c] = 1;
      }
      return exact[c];
    };
    for (int c = std::max(0, settings.clearance_cells); c >= 1; --c) {
      AtClearance& lower = exact_at(c - 1);
      if (c == 1 && lower.cells.empty()) break;
      // Kept when at.size() <= lower.size() * detour: a path of at most that many cells, one step fewer.
      AtClearance bounded;
      const bool unbounded = lower.cells.empty() || searched[c];
      if (!unbounded) bounded = search_at(c, static_cast<double>(lower.cells.size()) * detour - 1);
      AtClearance& at = unbounded ? exact_at(c) : bounded;
      if (!at.cells.empty() && (lower.cells.empty() || static_cast<double>(lower.cells.size()) * detour >=
                                                          static_cast<double>(at.cells.size())))
        return found_at(at, c);
    }
    AtClearance& none = exact_at(0);
    if (!none.cells.empty()) return found_at(none, 0);
    report_regions(none);
    result.failure = std::string(temporal ? "no temporal path" : "goal region unreachable") + " at " + res.str();
    return result;
  }
  for (int c = std::max(0, settings.clearance_cells); c >= 0; --c) {
    AtClearance at = search_at(c);
    if (!at.cells.empty()) {
      // Beyond the paper (cell search): a path that keeps clearance c only by a detour, more than
      // clearance_detour times the length (in cell steps) of the path at c - 1, gives way to that one (a robot
      // turned about to keep its distance from a wall it would pass straight by). Region paths run through
      // the regions' centres, so their lengths do not tell a detour: the region search keeps the paper's rule.
      const double detour = cell_search ? settings.clearance_detour : 0.0;
      while (detour > 0 && c > 0) {
        AtClearance lower = search_at(c - 1);
        if (lower.cells.empty() ||
            static_cast<double>(lower.cells.size()) * detour >= static_cast<double>(at.cells.size()))
          break;
        at = std::move(lower);
        --c;
      }
      return found_at(at, c);
    }
    report_regions(at);
    if (at.exhausted) {
      result.failure = "cell budget of " + std::to_string(settings.max_classified_cells) + " cells spent at " + res.str();
      return result;
    }
  }
  result.failure = std::string(temporal ? "no temporal path" : "goal region unreachable") + " at " + res.str();
  return result;
}

}  // namespace anthroplan
