// Plan time for every shipped problem and Cspace cells classified per second (make bench). Each problem is
// planned with the default settings (regions, eager, 32 cells per axis), with lazy cell search, and, side by
// side in the same run, with OMPL's RRTConnect (same collision world and certificate; 10 s limit). Every run
// gets a fresh collision world, built before the clock starts (its distance fields fill in on first use,
// during the run, alike for every planner); the time is the planner's own clock, the result record's
// times_s.total: from the call to the certified path (measuring the path afterwards is not part of it).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "baselines/ompl_planner.h"
#include "planner/planner.h"

namespace anthroplan::bench {
namespace {

void plan_problem(benchmark::State& st, const std::string& path, bool lazy) {
  const Problem problem = load_problem(path);
  PlannerSettings settings;
  if (lazy) {
    settings.search.search = GroupSearchSettings::Search::cells;
    settings.search.evaluation = GroupSearchSettings::Evaluation::lazy;
  }
  double cells = 0, cspace_s = 0;
  bool solved = true;
  std::unique_ptr<CollisionWorld> world;
  for (auto _ : st) {
    st.PauseTiming();  // the last run's world is freed, and this run's built, off the clock
    world = std::make_unique<CollisionWorld>(*problem.figure, problem.scene.environment, problem.scene.allowed);
    st.ResumeTiming();
    const PlanResult r = plan(problem, settings, *world);
    st.SetIterationTime(r.time_total_s);
    cells += static_cast<double>(r.cells);
    cspace_s += r.time_cspace_s + r.time_search_s;
    solved = solved && r.status == "solved" && r.certified;
  }
  st.counters["cells_per_s"] = cspace_s > 0 ? cells / cspace_s : 0;
  st.counters["cells"] = cells / static_cast<double>(st.iterations());
  st.counters["solved"] = solved ? 1 : 0;
}

void plan_problem_ompl(benchmark::State& st, const std::string& path, const std::string& planner) {
  const Problem problem = load_problem(path);
  OmplSettings settings;
  settings.planner = planner;
  int solved = 0, runs = 0;
  std::unique_ptr<CollisionWorld> world;
  for (auto _ : st) {
    st.PauseTiming();  // the last run's world is freed, and this run's built, off the clock
    world = std::make_unique<CollisionWorld>(*problem.figure, problem.scene.environment, problem.scene.allowed);
    st.ResumeTiming();
    const PlanResult r = plan_with_ompl(problem, settings, *world);
    st.SetIterationTime(r.time_total_s);
    solved += r.status == "solved" && r.certified;
    ++runs;
  }
  st.counters["solved"] = runs ? static_cast<double>(solved) / runs : 0;
}

const int registered = [] {
  std::vector<std::filesystem::path> problems;
  for (const auto& e : std::filesystem::directory_iterator(ANTHROPLAN_DATA_DIR "/problems"))
    if (e.path().extension() == ".yaml") problems.push_back(e.path());
  std::sort(problems.begin(), problems.end());
  for (const auto& p : problems)
    for (bool lazy : {false, true})
      benchmark::RegisterBenchmark(("BM_Plan/" + p.stem().string() + (lazy ? "/lazy_cells" : "/eager_regions")).c_str(),
                                   [p, lazy](benchmark::State& st) { plan_problem(st, p.string(), lazy); })
          ->Iterations(1)
          ->UseManualTime()
          ->Repetitions(5)
          ->ReportAggregatesOnly(true)
          ->Unit(benchmark::kMillisecond);
  for (const auto& p : problems)
    benchmark::RegisterBenchmark(("BM_Plan/" + p.stem().string() + "/ompl_RRTConnect").c_str(),
                                 [p](benchmark::State& st) { plan_problem_ompl(st, p.string(), "RRTConnect"); })
        ->Iterations(1)
        ->UseManualTime()
        ->Repetitions(5)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace
}  // namespace anthroplan::bench
