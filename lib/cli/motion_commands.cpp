#include "cli/motion_commands.h"

#include <filesystem>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "cli/problem_options.h"
#include "core/error.h"
#include "io/gltf_export.h"
#include "collision/exact_replay.h"
#include "io/recorded_plan.h"
#include "io/render.h"

namespace anthroplan::cli {

namespace {

const char* kProblemHelp =
    "The problem is the one the record names (a path as given to 'anthroplan plan', looked up from the current\n"
    "directory, then from the record's); give PROBLEM.yaml, or --urdf U [--srdf S] --scene S --request R for a\n"
    "published problem set, to name it yourself.\n";

const std::string kRenderHelp = std::string(
    "usage: anthroplan render RESULT.json -o FILM.png [--frames N] [--size WxH] [--at U] [PROBLEM.yaml]\n\n"
    "Ray-traces (Embree) the figure along the record's trajectory in its scene: a filmstrip of N evenly spaced\n"
    "moments side by side, or with --at U the single moment at fraction U in [0, 1] of the motion's duration.\n") +
    kProblemHelp +
    "Options:\n"
    "  -o FILE          the PNG to write\n"
    "  --frames N       moments in the filmstrip, 1 to 64 (default 6)\n"
    "  --size WxH       pixels of one frame (default 480x480)\n"
    "  --at U           a single frame at U in [0, 1]\n"
    "  --package-path DIR   where package:// meshes are looked up (repeatable)\n"
    "Exit status: 0 written, 2 bad input.\n";

const std::string kExportHelp = std::string(
    "usage: anthroplan export RESULT.json --gltf OUT.glb [PROBLEM.yaml]\n\n"
    "Writes the record's motion as an animated glTF 2.0 binary: every link a node with keyframed world\n"
    "transforms (timed at the joints' velocity limits), the obstacles static nodes; z is up.\n") +
    kProblemHelp +
    "Options:\n"
    "  --gltf FILE      the .glb to write\n"
    "  --package-path DIR   where package:// meshes are looked up (repeatable)\n"
    "Exit status: 0 written, 2 bad input.\n";

const std::string kVerifyHelp = std::string(
    "usage: anthroplan verify RESULT.json [--step X] [--threads N] [PROBLEM.yaml]\n\n"
    "Replays a solved record's trajectory with the exact (CGAL) backend alone, independently of the planner's\n"
    "fast checks and certificate: every point and enough configurations between consecutive points that no\n"
    "joint moves more than the step between two checked ones, every link against the environment and every\n"
    "self pair the figure and the scene check; every point against the joint limits; the first point against\n"
    "the problem's start and the last against its goal (within 1e-6, FORMATS.md); the trajectory's joint-space\n"
    "length against the record's metrics.length_rad. Prints what it checked and the first failure of each kind\n"
    "(the colliding pairs named).\n") +
    kProblemHelp +
    "Options:\n"
    "  --step X         the largest joint motion between checked configurations, rad (m for translations;\n"
    "                   default 0.01, at most 0.1)\n"
    "  --threads N      threads (default 0: all cores; the verdict is the same at any count)\n"
    "  --package-path DIR   where package:// meshes are looked up (repeatable)\n"
    "Exit status: 0 every claim holds, 1 one does not, 2 bad input (a record that is not solved among it).\n";

struct Loaded {
  RecordedPlan plan;
  Problem problem;
  std::vector<Eigen::VectorXd> trajectory;
};

/// Reads the record (args[0]) and, where `wanted` says so of it, its problem; `more` consumes the command's own
/// options.
Loaded load(const std::vector<std::string>& args, const std::function<bool(const std::vector<std::string>&, size_t&)>& more,
            const std::function<bool(const RecordedPlan&)>& wanted) {
  if (args.empty() || args[0].empty() || args[0][0] == '-') throw std::invalid_argument("expected RESULT.json first");
  ProblemOptions problem;
  for (size_t i = 1; i < args.size(); ++i) {
    if (more(args, i) || problem.consume(args, i)) continue;
    if (!args[i].empty() && args[i][0] == '-') throw std::invalid_argument("unknown option '" + args[i] + "'");
    throw std::invalid_argument("unexpected argument '" + args[i] + "'");
  }
  Loaded out;
  out.plan = read_result_record(args[0]);
  if (!wanted(out.plan)) return out;
  if (problem.problem.empty() && problem.urdf.empty()) {
    namespace fs = std::filesystem;
    const fs::path named(out.plan.problem);
    const fs::path beside = fs::path(args[0]).parent_path() / named;
    problem.problem = fs::exists(named) || named.is_absolute() || !fs::exists(beside) ? named.string() : beside.string();
    if (!fs::exists(problem.problem))
      throw InputError(args[0], 0, "the record's problem '" + out.plan.problem + "' is not found (as given, or beside the "
                                   "record: " + beside.string() + "); name the problem file after the record");
  }
  problem.validate();
  out.problem = problem.load();
  out.trajectory = trajectory_for(out.plan, *out.problem.figure);
  return out;
}

/// For render and export: the record's motion, which it must have.
bool has_motion(const RecordedPlan& plan) {
  if (plan.points.empty())
    throw InputError(plan.path, 0, "the record has no trajectory (status " + plan.status + "): nothing to show");
  return true;
}

/// Render and export show a motion as recorded; one the figure cannot make (points beyond its joint limits, by
/// more than verify's tolerance) is said on stderr, once.
void warn_outside_limits(const Loaded& loaded) {
  const Figure& figure = *loaded.problem.figure;
  const LimitViolations v = limit_violations(figure, loaded.trajectory, ReplaySettings{}.tolerance);
  if (v.points_outside == 0) return;
  std::cerr << "warning: " << loaded.plan.path << ": " << v.points_outside << " of " << loaded.trajectory.size()
            << " trajectory points lie outside the joint limits (the first, point " << v.first_point << ": "
            << figure.dof_names()[v.first_dof] << " by " << v.first_excess << "); shown as recorded ('anthroplan "
            << "verify' checks a record)\n";
}

std::string value(const std::vector<std::string>& args, size_t& i) {
  if (i + 1 >= args.size()) throw std::invalid_argument(args[i] + " expects a value");
  return args[++i];
}

}  // namespace

int render_command(const std::vector<std::string>& args) {
  return run_command("render", kRenderHelp.c_str(), args, [&] {
    RenderSettings settings;
    std::string out;
    const Loaded loaded = load(args, [&](const std::vector<std::string>& a, size_t& i) {
      if (a[i] == "-o") out = value(a, i);
      else if (a[i] == "--frames") settings.frames = option_int("--frames", value(a, i));
      else if (a[i] == "--at") settings.at = option_double("--at", value(a, i));
      else if (a[i] == "--size") {
        const std::string v = value(a, i);
        const size_t x = v.find('x');
        if (x == std::string::npos) throw std::invalid_argument("--size expects WxH (e.g. 640x480), got '" + v + "'");
        settings.width = option_int("--size", v.substr(0, x));
        settings.height = option_int("--size", v.substr(x + 1));
      } else return false;
      return true;
    }, has_motion);
    if (out.empty()) throw std::invalid_argument("-o FILM.png is required");
    refuse_input_as_output(out, loaded.problem, {loaded.plan.path});
    if (settings.at != -1.0 && (settings.at < 0.0 || settings.at > 1.0))
      throw std::invalid_argument("--at expects a number in [0, 1]");
    warn_outside_limits(loaded);
    const Image image = render_motion(loaded.problem, loaded.trajectory, settings);
    write_png(image, out);
    return 0;
  });
}

int export_command(const std::vector<std::string>& args) {
  return run_command("export", kExportHelp.c_str(), args, [&] {
    std::string out;
    const Loaded loaded = load(args, [&](const std::vector<std::string>& a, size_t& i) {
      if (a[i] != "--gltf") return false;
      out = value(a, i);
      return true;
    }, has_motion);
    if (out.empty()) throw std::invalid_argument("--gltf OUT.glb is required");
    refuse_input_as_output(out, loaded.problem, {loaded.plan.path});
    warn_outside_limits(loaded);
    const GltfSummary s = export_gltf(loaded.problem, loaded.trajectory, out);
    std::cout << out << ": " << s.link_nodes << " link nodes, " << s.obstacle_nodes << " obstacle nodes, "
              << s.keyframes << " keyframes over " << s.duration_s << " s\n";
    return 0;
  });
}

int verify_command(const std::vector<std::string>& args) {
  return run_command("verify", kVerifyHelp.c_str(), args, [&] {
    ReplaySettings settings;
    const Loaded loaded = load(args, [&](const std::vector<std::string>& a, size_t& i) {
      if (a[i] == "--step") {
        settings.step = option_double("--step", value(a, i));
        // Above 0.1 rad a replay checks little more than the points themselves (a step of 1e308: the points alone).
        if (!(settings.step > 0 && settings.step <= 0.1)) throw std::invalid_argument("--step expects a number in (0, 0.1] (rad)");
      } else if (a[i] == "--threads") {
        const int threads = option_int("--threads", value(a, i));
        if (threads < 0 || threads > kMaxThreads)
          throw std::invalid_argument("--threads expects a count in 0.." + std::to_string(kMaxThreads));
        settings.threads = static_cast<size_t>(threads);
      } else {
        return false;
      }
      return true;
    }, [](const RecordedPlan& plan) {
      if (plan.status != "solved")
        throw InputError(plan.path, 0, "the record is not solved (status " + plan.status + "): nothing to verify");
      return true;
    });
    const RecordedPlan& plan = loaded.plan;
    const Problem& problem = loaded.problem;
    const Figure& figure = *problem.figure;
    const CollisionWorld world(figure, problem.scene.environment, problem.scene.allowed);
    const ReplayReport r = replay_exactly(world, problem.start, problem.goal, loaded.trajectory, settings);
    auto number = [](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", v);
      return std::string(buf);
    };
    std::cout << plan.path << ": a solved trajectory of " << r.points << " points, replayed exactly at a step of "
              << number(settings.step) << ": " << r.configurations << " configurations\n";
    if (r.points == 0) std::cout << "  no trajectory points\n";
    if (r.points > 0) {
      std::cout << "  " << (r.start_error <= settings.tolerance ? "starts at the start" : "does NOT start at the start")
                << " (largest joint difference " << number(r.start_error) << "), "
                << (r.goal_error <= settings.tolerance ? "ends at the goal" : "does NOT end at the goal")
                << " (" << number(r.goal_error) << ")\n";
      if (r.points_outside_limits == 0) {
        std::cout << "  within the joint limits\n";
      } else {
        std::cout << "  NOT within the joint limits: points outside them " << r.points_outside_limits << "; the first, point "
                  << r.limit_point << ": " << figure.dof_names()[r.limit_dof] << " by " << number(r.limit_excess) << "\n";
      }
      if (r.collisions_skipped) {
        std::cout << "  collisions not replayed: the trajectory leaves the joint limits, and replaying it at this step "
                     "would take too many configurations\n";
      } else if (r.colliding_configurations == 0) {
        std::cout << "  collision-free\n";
      } else {
        std::cout << "  NOT collision-free: configurations in collision " << r.colliding_configurations << "; the first ";
        if (r.points == 1) std::cout << "at the only point";
        else std::cout << "between points " << r.collision_segment << " and " << r.collision_segment + 1 << ", at "
                       << number(r.collision_at) << " of the way";
        std::cout << ":";
        for (size_t c = 0; c < r.contacts.size(); ++c) std::cout << (c ? ", " : " ") << world.describe(r.contacts[c]);
        std::cout << "\n";
      }
    }
    // The record's length (metrics.length_rad) is the same sum over the same numbers: it matches to rounding.
    const bool length_matches = !plan.length_rad || std::abs(*plan.length_rad - r.length) <= 1e-9 * std::max(1.0, r.length);
    if (r.points > 0) {
      std::cout << "  joint-space length " << number(r.length) << " rad";
      if (plan.length_rad) std::cout << (length_matches ? " (the record: " : " (NOT what the record says: ") << number(*plan.length_rad) << ")";
      std::cout << "\n";
    }
    const bool valid = r.valid(settings.tolerance) && length_matches;
    std::cout << (valid ? "verified" : "NOT verified") << "\n";
    return valid ? 0 : 1;
  });
}

}  // namespace anthroplan::cli
