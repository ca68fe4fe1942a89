// Full-figure configuration checks per second, fast and exact (make bench). One thread.
#include <benchmark/benchmark.h>

#include "bench_fixtures.h"

namespace anthroplan::bench {
namespace {

const std::string kData = ANTHROPLAN_DATA_DIR;
const std::string kMbm = ANTHROPLAN_MBM_DIR "/problems/bookshelf_tall_both_arms_easy_baxter/";

Scenario& baxter() {
  static Scenario s = [] {
    FigureSource fs;
    fs.urdf_path = kData + "/external/baxter/baxter_mbm.urdf";
    fs.srdf_path = kData + "/external/baxter/baxter.srdf";
    return make_scenario(assemble_problem(fs, kMbm + "scene0001.yaml", kMbm + "request0001.yaml"), 1000, 7);
  }();
  return s;
}

Scenario& human() {
  static Scenario s = make_scenario(load_problem(kData + "/problems/human_clutter.yaml"), 1000, 7);
  return s;
}

Scenario& bomb_robot() {
  static Scenario s = make_scenario(load_problem(kData + "/problems/bomb_robot_clutter.yaml"), 1000, 7);
  return s;
}

enum class Mode { fast, exact, conservative, kinematics, fast_environment, fast_self };

void run(benchmark::State& st, Scenario& s, bool valid_only, Mode mode) {
  const auto& qs = valid_only ? s.valid : s.random;
  const Figure& figure = *s.problem.figure;
  FigureState state;
  size_t i = 0, collisions = 0;
  for (auto _ : st) {
    const Eigen::VectorXd& q = qs[i++ % qs.size()];
    forward_kinematics(figure, q, state);
    bool hit = false;
    switch (mode) {
      case Mode::fast: hit = s.world->in_collision(state, s.world->full_query()); break;
      case Mode::exact: hit = s.world->in_collision_exact(state, s.world->full_query()); break;
      case Mode::conservative: hit = s.world->maybe_in_collision(state, s.world->full_query()); break;
      case Mode::kinematics: hit = state.X_WB.empty(); break;
      case Mode::fast_environment: hit = s.world->in_collision(state, s.environment_only); break;
      case Mode::fast_self: hit = s.world->in_collision(state, s.self_only); break;
    }
    collisions += hit;
    benchmark::DoNotOptimize(hit);
  }
  st.counters["colliding"] = static_cast<double>(collisions) / static_cast<double>(st.iterations());
  st.SetItemsProcessed(st.iterations());
}

#define ANTHROPLAN_BENCH(name, scenario, valid, mode)                                  \
  void name(benchmark::State& st) { run(st, scenario(), valid, mode); }               \
  BENCHMARK(name)

ANTHROPLAN_BENCH(BM_Baxter_Kinematics, baxter, false, Mode::kinematics);
ANTHROPLAN_BENCH(BM_Baxter_Fast_Random, baxter, false, Mode::fast);
ANTHROPLAN_BENCH(BM_Baxter_Fast_Valid, baxter, true, Mode::fast);
ANTHROPLAN_BENCH(BM_Baxter_Conservative_Valid, baxter, true, Mode::conservative);
ANTHROPLAN_BENCH(BM_Baxter_FastEnvironmentOnly_Valid, baxter, true, Mode::fast_environment);
ANTHROPLAN_BENCH(BM_Baxter_FastSelfOnly_Valid, baxter, true, Mode::fast_self);
ANTHROPLAN_BENCH(BM_Baxter_Exact_Random, baxter, false, Mode::exact);
ANTHROPLAN_BENCH(BM_Baxter_Exact_Valid, baxter, true, Mode::exact);
ANTHROPLAN_BENCH(BM_Human_Kinematics, human, false, Mode::kinematics);
ANTHROPLAN_BENCH(BM_Human_Fast_Random, human, false, Mode::fast);
ANTHROPLAN_BENCH(BM_Human_Fast_Valid, human, true, Mode::fast);
ANTHROPLAN_BENCH(BM_Human_FastEnvironmentOnly_Valid, human, true, Mode::fast_environment);
ANTHROPLAN_BENCH(BM_Human_FastSelfOnly_Valid, human, true, Mode::fast_self);
ANTHROPLAN_BENCH(BM_Human_Exact_Random, human, false, Mode::exact);
ANTHROPLAN_BENCH(BM_Human_Exact_Valid, human, true, Mode::exact);
ANTHROPLAN_BENCH(BM_BombRobot_Kinematics, bomb_robot, false, Mode::kinematics);
ANTHROPLAN_BENCH(BM_BombRobot_Fast_Random, bomb_robot, false, Mode::fast);
ANTHROPLAN_BENCH(BM_BombRobot_Fast_Valid, bomb_robot, true, Mode::fast);
ANTHROPLAN_BENCH(BM_BombRobot_FastEnvironmentOnly_Valid, bomb_robot, true, Mode::fast_environment);
ANTHROPLAN_BENCH(BM_BombRobot_FastSelfOnly_Valid, bomb_robot, true, Mode::fast_self);
ANTHROPLAN_BENCH(BM_BombRobot_Exact_Valid, bomb_robot, true, Mode::exact);

}  // namespace
}  // namespace anthroplan::bench

BENCHMARK_MAIN();
