#include "io/result_record.h"

#include "io/json_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace anthroplan {

namespace {

const char* search_name(GroupSearchSettings::Search s) { return s == GroupSearchSettings::Search::regions ? "regions" : "cells"; }
const char* evaluation_name(GroupSearchSettings::Evaluation e) { return e == GroupSearchSettings::Evaluation::eager ? "eager" : "lazy"; }

/// The metrics of one trajectory (FORMATS.md's keys, then ours).
void write_metrics(Json& j, const PathMetrics& m, bool solved) {
  auto number = [&](const char* key, double v) {
    j.key(key);
    solved ? j.value(v) : j.null();  // an unsolved run has no trajectory to measure: null
  };
  number("length_rad", m.length_rad);
  number("min_clearance_m", m.min_clearance_m);
  number("mean_clearance_m", m.mean_clearance_m);
  number("jerk", m.jerk);
  number("smoothness", m.smoothness);
  number("duration_s", m.duration_s);
  j.key("reversals");
  solved ? j.value(m.reversals) : j.null();
  j.key("end_effector_length_m").begin_object();
  if (solved)
    for (const auto& [name, len] : m.end_effector_length_m) j.key(name).value(len);
  j.end_object();
}

}  // namespace

std::string result_record_json(const Problem& problem, const std::string& problem_label, const PlannerSettings& settings,
                               const PlanResult& r) {
  SmoothingSettings none;
  none.method = SmoothingSettings::Method::none;
  return result_record_json(problem, problem_label, settings, r, none);
}

std::string result_record_json(const Problem& problem, const std::string& problem_label, const PlannerSettings& settings,
                               const PlanResult& r, const SmoothingSettings& smoothing) {
  const Figure& f = *problem.figure;
  Json j;
  j.begin_object();
  j.key("format").value("anthroplan-result/1");
  j.key("problem").value(problem_label);
  j.key("planner").value(r.planner);
  j.key("settings").begin_object();
  j.key("joints_per_group").value(settings.grouping.joints_per_group);
  j.key("resolution").value(settings.resolution);
  j.key("clearance_cells").value(settings.search.clearance_cells);
  j.key("clearance_detour").value(settings.search.clearance_detour);  // beyond FORMATS.md
  j.key("parameter").value(settings.search.temporal ? "temporal" : "nontemporal");
  j.key("search").value(search_name(settings.search.search));
  j.key("evaluation").value(evaluation_name(settings.search.evaluation));
  j.key("branch_order").begin_array();
  for (const auto& b : settings.grouping.branch_order) j.value(b);
  j.end_array();
  j.key("backtrack_budget").value(settings.backtrack_budget);
  j.key("first_group_linkage").value(first_group_linkage_name(settings.first_group_linkage));
  j.key("lookahead").value(settings.lookahead);
  j.key("lookahead_budget").value(settings.lookahead_cell_fraction);
  j.key("repair").value(settings.repair);
  j.key("repair_budget").value(settings.repair_budget);  // beyond FORMATS.md
  j.key("replan_other_search").value(settings.replan_other_search);  // beyond FORMATS.md
  j.key("block_classification").value(settings.block_classification);
  j.key("direct_first").value(settings.direct_first);
  j.key("playback_step").value(settings.playback_step);
  j.key("certify_step").value(settings.certify_step);
  j.key("time_limit_s").value(settings.time_limit_s);
  j.key("smooth").value(r.smoothing == "ompl:PathSimplifier" ? "ompl" : smoothing_method_name(smoothing.method));
  j.key("smoothing_algorithm").value(smoothing.algorithm == SmoothingSettings::Algorithm::gradient ? "gradient" : "derivative_free");
  j.key("safety_distance_m").value(smoothing.safety_distance_m);
  j.end_object();
  j.key("seed").value(settings.seed);
  j.key("status").value(r.status);
  j.key("failure");
  if (r.status == "solved") j.null();
  else {
    j.begin_object();
    j.key("group").value(r.failure_group);
    j.key("reason").value(r.failure_reason.empty() ? r.status : r.failure_reason);
    j.end_object();
  }
  j.key("times_s").begin_object();
  j.key("total").value(r.time_total_s);
  j.key("cspace").value(r.time_cspace_s);
  j.key("search").value(r.time_search_s);
  j.key("smoothing").value(r.time_smoothing_s);
  j.key("certify").value(r.time_certify_s);
  j.end_object();
  j.key("counts").begin_object();
  j.key("collision_checks").value(r.collision_checks);
  j.key("cells").value(r.cells);
  j.key("regions").value(r.regions);
  j.key("backtracks").value(r.backtracks);
  j.key("direct").value(r.direct);  // beyond FORMATS.md: the straight start-goal motion was the plan
  // Beyond FORMATS.md: the plans made by groups, and the settings of the last (the trajectory's) where it
  // differs from the record's settings (a re-plan).
  j.key("plans").value(r.plans);
  j.end_object();
  if (r.plans > 1) {
    j.key("last_plan").begin_object();
    j.key("search").value(search_name(r.last_plan_search.search));
    j.key("evaluation").value(evaluation_name(r.last_plan_search.evaluation));
    j.key("clearance_cells").value(r.last_plan_search.clearance_cells);
    j.key("resolution").value(r.last_plan_resolution);
    j.end_object();
  }
  j.key("metrics").begin_object();
  const bool solved = r.status == "solved";
  write_metrics(j, r.metrics, solved);
  j.key("certified").value(r.certified);
  // Beyond FORMATS.md's keys: how the certificate was obtained ("continuous": the motion bound covers every
  // segment, and certified_max_step_rad is 0; "discrete": some pieces were checked at that step).
  j.key("certified_max_step_rad").value(r.certified_max_step);
  j.key("certificate").value(!r.certified ? "none" : r.certified_continuous ? "continuous" : "discrete");
  j.key("repairs").value(r.repairs);
  j.end_object();
  // Beyond FORMATS.md: what the smoothing stage did, and the metrics of the planner's own trajectory.
  j.key("smoothing").begin_object();
  j.key("method").value(r.smoothing);
  j.key("shortcuts").value(r.smoothing_shortcuts);
  j.key("partial_shortcuts").value(r.smoothing_partial_shortcuts);
  j.key("evaluations").value(r.smoothing_evaluations);
  j.key("reverted_segments").value(r.smoothing_reverted);
  j.key("straight_start").value(r.smoothing_straight_start);
  j.key("optimizer_stop");
  r.smoothing_stop.empty() ? j.null() : j.value(r.smoothing_stop);
  j.key("raw_metrics");
  if (r.smoothing == "none" || !solved) j.null();
  else {
    j.begin_object();
    write_metrics(j, r.raw_metrics, true);
    j.end_object();
  }
  j.end_object();
  j.key("joint_trajectory").begin_object();
  j.key("joint_names").begin_array();
  for (const auto& n : f.dof_names()) j.value(n);
  j.end_array();
  j.key("points").begin_array();
  const std::vector<double> time = timestamps_at_velocity_limits(f, r.trajectory);
  for (size_t i = 0; i < r.trajectory.size(); ++i) {
    j.begin_object();
    j.key("positions").begin_array();
    for (int d = 0; d < f.dof_count(); ++d) j.value(r.trajectory[i][d]);
    j.end_array();
    j.key("time_from_start").value(time[i]);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  j.key("groups").begin_array();
  for (const auto& g : r.groups) {
    j.begin_object();
    j.key("joints").begin_array();
    if (g.spec.has_parameter) j.value("t");
    for (int d : g.spec.dofs) j.value(f.dof_names()[d]);
    j.end_array();
    j.key("branch").value(g.spec.branch);
    j.key("resolution").begin_array();
    for (int c : g.resolution) j.value(c);
    j.end_array();
    j.key("free_fraction").value(g.free_fraction);
    j.key("clearance_cells_used").value(g.clearance_cells_used);
    j.key("regions").value(g.regions);
    j.key("cells_classified").value(g.cells_classified);
    j.key("path").begin_array();
    for (const auto& p : g.path) {
      j.begin_array();
      for (double v : p) j.value(v);
      j.end_array();
    }
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  fs::path target(path);
  // A symbolic link is written through: its target replaced (or made), the link kept.
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target)); ++hops) {
    if (hops == 40) throw std::runtime_error("cannot write " + path + ": symbolic links in a loop");
    const fs::path to = fs::read_symlink(target);
    target = to.is_absolute() ? to : target.parent_path() / to;
  }
  if (target.has_parent_path() && !fs::exists(target.parent_path())) fs::create_directories(target.parent_path());
  const fs::file_status status = fs::status(target);
  if (fs::is_directory(status)) throw std::runtime_error("cannot write " + path + ": it is a directory");
  // A device, a FIFO or a socket would be replaced by the renamed file: refused.
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw std::runtime_error("cannot write " + path + ": it exists and is not a regular file");
  const std::string tmp = target.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << text;
    if (!out.flush()) {
      std::filesystem::remove(tmp);
      throw std::runtime_error("cannot write " + path);
    }
  }
  std::error_code error;
  std::filesystem::rename(tmp, target, error);
  if (error) {
    std::filesystem::remove(tmp);
    throw std::runtime_error("cannot write " + path + ": " + error.message());
  }
}

}  // namespace anthroplan
