#include "cspace/cspace_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <exception>
#include <thread>

#include "core/parallel.h"

namespace anthroplan {

CspaceGrid::CspaceGrid(std::vector<GridAxis> axes) : axes_(std::move(axes)) {
  if (axes_.empty() || axes_.size() > 4) throw std::invalid_argument("a Cspace grid has 1 to 4 axes");
  stride_.assign(axes_.size(), 1);
  for (int a = dims() - 1; a >= 0; --a) {
    if (axes_[a].cells < 1 || !(axes_[a].lo < axes_[a].hi)) throw std::invalid_argument("bad Cspace grid axis");
    stride_[a] = count_;
    count_ *= axes_[a].cells;
  }
  state_.reset(static_cast<size_t>(count_));
}

std::vector<int> CspaceGrid::coords(int64_t cell) const {
  std::vector<int> c(dims());
  for (int a = 0; a < dims(); ++a) {
    c[a] = static_cast<int>(cell / stride_[a]);
    cell %= stride_[a];
  }
  return c;
}

int64_t CspaceGrid::index(const std::vector<int>& c) const {
  int64_t i = 0;
  for (int a = 0; a < dims(); ++a) i += c[a] * stride_[a];
  return i;
}

void CspaceGrid::pin(const std::vector<double>& point) {
  const int64_t cell = cell_of(point);
  for (auto& [c, p] : pins_)
    if (c == cell) {
      p = point;
      return;
    }
  pins_.emplace_back(cell, point);
}

std::vector<double> CspaceGrid::centre(int64_t cell) const {
  std::vector<double> p;
  centre(cell, p);
  return p;
}

void CspaceGrid::centre(int64_t cell, std::vector<double>& p) const {
  for (const auto& [c, pinned] : pins_)
    if (c == cell) {
      p = pinned;
      return;
    }
  const std::array<int, 4> c = coords4(cell);
  p.resize(static_cast<size_t>(dims()));
  for (int a = 0; a < dims(); ++a)
    p[a] = axes_[a].lo + (c[a] + 0.5) * (axes_[a].hi - axes_[a].lo) / axes_[a].cells;
}

int64_t CspaceGrid::represented_cell(const std::vector<double>& point) const {
  if (static_cast<int>(point.size()) != dims()) return -1;
  const int64_t cell = cell_of(point);
  for (const auto& [c, p] : pins_)
    if (c == cell) return p == point ? cell : -1;
  const std::array<int, 4> k = coords4(cell);
  for (int a = 0; a < dims(); ++a)  // as centre()
    if (point[a] != axes_[a].lo + (k[a] + 0.5) * (axes_[a].hi - axes_[a].lo) / axes_[a].cells) return -1;
  return cell;
}

int64_t CspaceGrid::cell_of(const std::vector<double>& point) const {
  int64_t i = 0;
  for (int a = 0; a < dims(); ++a) {
    const double u = (point[a] - axes_[a].lo) / (axes_[a].hi - axes_[a].lo) * axes_[a].cells;
    i += std::clamp(static_cast<int>(std::floor(u)), 0, axes_[a].cells - 1) * stride_[a];
  }
  return i;
}

int64_t CspaceGrid::classify_all(const CellTest& test, int threads, const BlockTest& block_test) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Top-level blocks of up to 8 cells per axis; thread k takes blocks k, k + threads, ... Every cell's state
  // is its own test's answer (a block said free only where every cell is free), so the map does not depend
  // on `threads`.
  constexpr int kTop = 8;
  std::vector<int> blocks_per_axis(dims());
  int64_t blocks = 1;
  for (int a = 0; a < dims(); ++a) blocks *= (blocks_per_axis[a] = (axes_[a].cells + kTop - 1) / kTop);
  std::vector<Counts> counts(threads);
  std::vector<std::exception_ptr> failure(threads);
  auto work = [&](int k) {
    try {
      for (int64_t b = k; b < blocks; b += threads) {
        std::vector<int> lo(dims()), hi(dims());
        int64_t rest = b;
        for (int a = dims() - 1; a >= 0; --a) {
          const int i = static_cast<int>(rest % blocks_per_axis[a]);
          rest /= blocks_per_axis[a];
          lo[a] = i * kTop;
          hi[a] = std::min(axes_[a].cells - 1, lo[a] + kTop - 1);
        }
        classify_block(lo, hi, test, block_test, counts[k]);
      }
    } catch (...) {
      failure[k] = std::current_exception();
    }
  };
  // One index per thread (core/parallel.h: where no more threads can be started, their shares run here).
  parallel_for(static_cast<size_t>(threads), [&](size_t k) { work(static_cast<int>(k)); }, static_cast<size_t>(threads));
  for (const auto& f : failure)
    if (f) std::rethrow_exception(f);
  int64_t n = 0;
  for (const Counts& c : counts) {
    n += c.cells;
    free_ += c.free;
    cell_tests_ += c.cell_tests;
    block_tests_ += c.block_tests;
  }
  classified_ += n;
  return n;
}

void CspaceGrid::classify_block(const std::vector<int>& lo, const std::vector<int>& hi, const CellTest& test,
                                const BlockTest& block_test, Counts& counts) {
  int64_t cells = 1;
  for (int a = 0; a < dims(); ++a) cells *= hi[a] - lo[a] + 1;
  auto for_each_cell = [&](auto f) {
    std::vector<int> x = lo;
    while (true) {
      f(index(x));
      int a = dims() - 1;
      while (a >= 0 && ++x[a] > hi[a]) {
        x[a] = lo[a];
        --a;
      }
      if (a < 0) return;
    }
  };
  if (block_test && cells >= kMinBlockCells) {
    std::vector<int> mid(dims());
    for (int a = 0; a < dims(); ++a) mid[a] = (lo[a] + hi[a]) / 2;
    const std::vector<double> c = centre(index(mid));
    // The box of the block's points: its corner cells' centres, grown to hold the pinned points in it.
    std::vector<double> pmin = centre(index(lo)), pmax = centre(index(hi));
    for (const auto& [cell, p] : pins_) {
      const std::vector<int> x = coords(cell);
      bool inside = true;
      for (int a = 0; a < dims(); ++a) inside = inside && x[a] >= lo[a] && x[a] <= hi[a];
      if (!inside) continue;
      for (int a = 0; a < dims(); ++a) {
        pmin[a] = std::min(pmin[a], p[a]);
        pmax[a] = std::max(pmax[a], p[a]);
      }
    }
    std::vector<double> half(dims());
    for (int a = 0; a < dims(); ++a) half[a] = std::max(c[a] - pmin[a], pmax[a] - c[a]);
    ++counts.block_tests;
    const BlockVerdict verdict = block_test(c, half);
    if (verdict != BlockVerdict::unknown) {
      const uint8_t to = verdict == BlockVerdict::free ? 1 : 2;
      for_each_cell([&](int64_t k) {
        if (state_[k] == 0) {
          state_[k] = to;
          ++counts.cells;
          counts.free += to == 1;
        }
      });
      return;
    }
  }
  // A block the test cannot settle whole is tested cell by cell, not halved: halves of a block near an obstacle
  // were seldom settled either, and their failed tests cost more than the cells they settled (3-9% of the
  // shipped problems' planning with free blocks alone; with forbidden ones too, 10-16% more instructions on
  // three of four shipped problems).
  std::vector<double> point;
  for_each_cell([&](int64_t k) {
    if (state_[k] != 0) return;
    centre(k, point);
    state_[k] = test(point) ? 2 : 1;
    counts.free += state_[k] == 1;
    ++counts.cells;
    ++counts.cell_tests;
  });
}

bool CspaceGrid::forbidden(int64_t cell, const CellTest& test) {
  if (state_[cell] == 0) {
    thread_local std::vector<double> point;  // reused: no allocation per cell
    centre(cell, point);
    state_[cell] = test(point) ? 2 : 1;
    free_ += state_[cell] == 1;
    ++classified_;
    ++cell_tests_;
  }
  return state_[cell] == 2;
}

double CspaceGrid::free_fraction() const {
  return classified_ ? static_cast<double>(free_) / static_cast<double>(classified_) : 0.0;
}

namespace {

/// One pass of the Felzenszwalb-Huttenlocher 1-D squared distance transform over f (length n) into d.
void edt_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (!std::isfinite(f[v[k]])) {  // the envelope so far is empty
      v[k] = q;
      continue;
    }
    double s = ((f[q] + q * 1.0 * q) - (f[v[k]] + v[k] * 1.0 * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (k > 0 && s <= z[k]) {
      --k;
      s = ((f[q] + q * 1.0 * q) - (f[v[k]] + v[k] * 1.0 * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  if (!std::isfinite(f[v[0]])) {
    std::fill(d.begin(), d.end(), inf);
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * 1.0 * (q - v[k]) + f[v[k]];
  }
}

}  // namespace

void CspaceGrid::compute_distance_transform() {
  const double inf = std::numeric_limits<double>::infinity();
  edt_sq_.assign(count_, inf);
  for (int64_t c = 0; c < count_; ++c)
    if (state_[c] == 2) edt_sq_[c] = 0.0;
  // Separable: one 1-D transform along each axis in turn.
  for (int a = 0; a < dims(); ++a) {
    const int n = axes_[a].cells;
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<int> v(n);
    for (int64_t base = 0; base < count_; ++base) {
      if ((base / stride_[a]) % n != 0) continue;  // one line per start cell with coordinate 0 on axis a
      for (int i = 0; i < n; ++i) f[i] = edt_sq_[base + i * stride_[a]];
      edt_1d(f, d, v, z);
      for (int i = 0; i < n; ++i) edt_sq_[base + i * stride_[a]] = d[i];
    }
  }
}

}  // namespace anthroplan
