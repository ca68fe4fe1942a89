// Cspace classification (make bench): one group's 64 x 64 x 64 grid classified whole, the way the region search
// does it (CspaceGrid::classify_all), against a scene of 100,000 triangles and more. The group is Baxter's
// right shoulder and elbow (s0, s1, e0 over their joint limits; every other joint at the MotionBenchMaker
// request's start); it checks the links those joints move against the environment and against every other
// link. The scene is MotionBenchMaker bookshelf 0001 with a torus mesh of 100,000 triangles (250 x 200
// quads) around the right arm's reach, so that the grid holds free and forbidden cells and the mesh is
// near most of them. Each cell's verdict is the fast path's, which equals the exact one (the fast-against-exact
// tests); with blocks, boxes of cells are settled at once where the motion bound proves them free, the way
// the planner does. Every repetition classifies a fresh grid in the same collision world: the first fills the
// distance fields it touches, the later ones find them filled (the median is the warm figure).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "collision/motion_bound.h"
#include "cspace/cspace_grid.h"
#include "scene/problem.h"

namespace anthroplan::bench {
namespace {

const std::string kData = ANTHROPLAN_DATA_DIR;
const std::string kMbm = ANTHROPLAN_MBM_DIR "/problems/bookshelf_tall_both_arms_easy_baxter/";
constexpr int kCells = 64;

struct Group {
  Problem problem;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<MotionBound> bound;
  CollisionQuery query;
  std::vector<int> dofs;
  std::vector<GridAxis> axes;
  size_t triangles = 0;
};

Group& group() {
  static Group g = [] {
    Group s;
    FigureSource fs;
    fs.urdf_path = kData + "/external/baxter/baxter_mbm.urdf";
    fs.srdf_path = kData + "/external/baxter/baxter.srdf";
    s.problem = assemble_problem(fs, kMbm + "scene0001.yaml", kMbm + "request0001.yaml");
    // The torus lies flat at shoulder height in front of the right shoulder, its tube crossing the arm's reach.
    const Figure& f = *s.problem.figure;
    const auto ring = std::make_shared<const TriangleMesh>(torus_mesh(0.35, 0.06, 250, 200));
    s.problem.scene.environment.obstacles.push_back(
        {"torus", {{Shape::from_mesh(ring, "torus"), pose_from_xyz_rpy(Vec3(0.55, -0.45, 0.25), Vec3::Zero())}}});
    s.world = std::make_unique<CollisionWorld>(f, s.problem.scene.environment, s.problem.scene.allowed);
    s.bound = std::make_unique<MotionBound>(*s.world);
    for (const auto& piece : s.world->environment_geometry().pieces()) s.triangles += piece.mesh_W.triangles.size();
    for (const char* name : {"right_s0", "right_s1", "right_e0"}) {
      const int d = f.find_dof(name);
      s.dofs.push_back(d);
      s.axes.push_back({f.lower(d), f.upper(d), kCells});
    }
    // The links the group's joints move, against the environment and against every link in an enabled pair.
    std::vector<char> moved(f.links().size(), 0);
    for (size_t l = 0; l < f.links().size(); ++l)
      for (int d : s.dofs) moved[l] = moved[l] || s.bound->coefficients()(static_cast<Eigen::Index>(l), d) > 0;
    std::vector<int> links;
    for (int l : s.world->full_query().environment_links())
      if (moved[l]) links.push_back(l);
    std::vector<std::pair<int, int>> pairs;
    for (auto [a, b] : s.world->full_query().self_pairs())
      if (moved[a] || moved[b]) pairs.emplace_back(a, b);
    s.query = s.world->make_query(std::move(links), std::move(pairs));
    return s;
  }();
  return g;
}

void classify(benchmark::State& st, bool blocks, int threads) {
  Group& g = group();
  const Figure& f = *g.problem.figure;
  auto configure = [&](const std::vector<double>& p, Eigen::VectorXd& q) {
    q = g.problem.start;
    for (size_t i = 0; i < g.dofs.size(); ++i) q[g.dofs[i]] = p[i];
  };
  const CellTest forbidden = [&](const std::vector<double>& p) {
    thread_local Eigen::VectorXd q;
    thread_local FigureState state;
    configure(p, q);
    forward_kinematics(f, q, state);
    return g.world->in_collision(state, g.query);
  };
  // As the planner's block test: free when every link keeps more clearance than the box's joint ranges move it,
  // forbidden when a link lies deeper in an obstacle or another link than they move it.
  const BlockTest block_test = [&](const std::vector<double>& c, const std::vector<double>& half) {
    thread_local Eigen::VectorXd q, dev;
    thread_local LinkMargins margins;
    thread_local FigureState state;
    configure(c, q);
    dev = Eigen::VectorXd::Zero(f.dof_count());
    for (size_t i = 0; i < g.dofs.size(); ++i) dev[g.dofs[i]] = half[i];
    g.bound->link_margins(dev, margins);
    forward_kinematics(f, q, state);
    if (g.world->clear_by(state, g.query, margins, false)) return BlockVerdict::free;
    return g.world->collides_throughout(state, g.query, margins) ? BlockVerdict::forbidden : BlockVerdict::unknown;
  };
  int64_t cells = 0, tested = 0, block_tests = 0;
  double free_fraction = 0;
  const uint64_t fallbacks_before = g.world->exact_fallbacks();
  for (auto _ : st) {
    CspaceGrid grid(g.axes);
    cells += grid.classify_all(forbidden, threads, blocks ? block_test : BlockTest{});
    tested += grid.cell_tests();
    block_tests += grid.block_tests();
    free_fraction = grid.free_fraction();
  }
  st.counters["cells_per_s"] = benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
  st.counters["free"] = free_fraction;
  st.counters["cells_tested"] = static_cast<double>(tested) / static_cast<double>(cells);
  st.counters["block_tests"] = static_cast<double>(block_tests) / static_cast<double>(st.iterations());
  st.counters["triangles"] = static_cast<double>(g.triangles);
  // Cells the conservative tiers could not decide, answered by the exact (CGAL) test.
  st.counters["exact_fallbacks"] =
      static_cast<double>(g.world->exact_fallbacks() - fallbacks_before) / static_cast<double>(cells);
}

void register_all() {
  for (bool blocks : {true, false})
    for (int threads : {2, 1})
      benchmark::RegisterBenchmark(
          (std::string("BM_Classify64Cubed/") + (blocks ? "blocks" : "cells") + "/threads:" + std::to_string(threads)).c_str(),
          [blocks, threads](benchmark::State& st) { classify(st, blocks, threads); })
          ->Iterations(1)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
}

const int registered = (register_all(), 0);

}  // namespace
}  // namespace anthroplan::bench

BENCHMARK_MAIN();
