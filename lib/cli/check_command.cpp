#include "cli/check_command.h"

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "collision/collision_world.h"
#include "core/error.h"
#include "cli/problem_options.h"

namespace anthroplan::cli {

namespace {

const char* kHelp =
    "usage: anthroplan check PROBLEM.yaml [--package-path DIR]...\n"
    "       anthroplan check --urdf U [--srdf S] --scene SCENE.yaml --request REQUEST.yaml [--package-path DIR]...\n\n"
    "Prints the figure (DOF, joints, limits), the obstacles, and whether the start and goal are within the joint\n"
    "limits and collision-free (exact test; colliding link pairs named), with their clearance (m).\n"
    "Options:\n"
    "  --package-path DIR   where package:// meshes are looked up after the URDF's directories (repeatable)\n"
    "  --brief              one line per problem: '<name> start ok|INVALID goal ok|INVALID'\n"
    "Exit status: 0 start and goal valid, 1 either invalid, 2 bad input.\n";

struct Options {
  ProblemOptions problem;
  bool brief = false;
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    if (o.problem.consume(args, i)) continue;
    if (args[i] == "--brief") o.brief = true;
    else if (!args[i].empty() && args[i][0] == '-') throw std::invalid_argument("unknown option '" + args[i] + "'");
    else throw std::invalid_argument("unexpected argument '" + args[i] + "'");
  }
  o.problem.validate();
  return o;
}

std::string shape_summary(const Obstacle& o) {
  std::map<std::string, int> kinds;
  for (const auto& s : o.shapes) {
    const char* k = s.shape.type == ShapeType::box ? "box" : s.shape.type == ShapeType::cylinder ? "cylinder"
                    : s.shape.type == ShapeType::sphere ? "sphere" : "mesh";
    ++kinds[k];
  }
  std::string out;
  for (const auto& [k, n] : kinds) out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + k;
  return out.empty() ? "no shapes" : out;
}

/// Prints the verdict on one configuration; returns whether it is valid.
bool report_state(const char* label, const Eigen::VectorXd& q, const CollisionWorld& world, bool brief) {
  const Figure& figure = world.figure();
  std::vector<std::string> problems;
  for (int i = 0; i < figure.dof_count(); ++i)
    if (q[i] < figure.lower(i) - 1e-9 || q[i] > figure.upper(i) + 1e-9) {
      std::ostringstream s;
      s << figure.dof_names()[i] << " = " << q[i] << " outside [" << figure.lower(i) << ", " << figure.upper(i) << "]";
      problems.push_back(s.str());
    }
  FigureState state;
  forward_kinematics(figure, q, state);
  std::vector<Contact> contacts;
  world.in_collision_exact(state, world.full_query(), &contacts);
  const bool valid = problems.empty() && contacts.empty();
  if (brief) return valid;
  std::cout << std::left << std::setw(8) << label << (valid ? "valid" : "INVALID") << "\n";
  for (const auto& p : problems) std::cout << "  outside limits: " << p << "\n";
  for (const auto& c : contacts) std::cout << "  in collision: " << world.describe(c) << "\n";
  int nearest = -1;
  const DistanceBound clearance = world.clearance(state, world.full_query(), 5e-4, 4000, &nearest);
  if (nearest >= 0 && std::isfinite(clearance.upper_m)) {
    std::cout << std::fixed << std::setprecision(4) << "  clearance " << std::max(0.0, clearance.lower_m)
              << " m (exact distance within [" << clearance.lower_m << ", " << clearance.upper_m << "] m; nearest link "
              << figure.links()[nearest].name << ")\n" << std::defaultfloat;
  } else {
    std::cout << "  clearance: no obstacles\n";
  }
  return valid;
}

}  // namespace

int check_command(const std::vector<std::string>& args) {
  return run_command("check", kHelp, args, [&] {
    const Options o = parse(args);
    const Problem p = o.problem.load();
    for (const auto& w : p.warnings) std::cerr << "warning: " << w << "\n";
    const Figure& figure = *p.figure;
    const CollisionWorld world(figure, p.scene.environment, p.scene.allowed);
    if (!o.brief) {
      std::cout << "problem " << p.name << "\n";
      std::cout << "figure  " << figure.name() << " (" << p.figure_source.urdf_path << ")\n"
                << "  " << figure.dof_count() << " DOF, " << figure.links().size() << " links ("
                << figure.links_with_geometry() << " with collision geometry), "
                << world.full_query().self_pairs().size() << " self-collision pairs checked\n";
      for (int i = 0; i < figure.dof_count(); ++i)
        std::cout << "  " << std::left << std::setw(24) << figure.dof_names()[i] << " [" << figure.lower(i) << ", "
                  << figure.upper(i) << "]\n";
      const auto& obstacles = p.scene.environment.obstacles;
      std::cout << "scene   " << (p.scene_path.empty() ? "(none)" : p.scene_path) << ": " << obstacles.size()
                << " obstacles, " << p.scene.allowed.size() << " allowed collision entries\n";
      for (const auto& ob : obstacles) std::cout << "  " << std::left << std::setw(24) << ob.id << shape_summary(ob) << "\n";
    }
    const bool start_ok = report_state("start", p.start, world, o.brief);
    const bool goal_ok = report_state("goal", p.goal, world, o.brief);
    if (o.brief)
      std::cout << p.name << " start " << (start_ok ? "ok" : "INVALID") << " goal " << (goal_ok ? "ok" : "INVALID") << "\n";
    return start_ok && goal_ok ? 0 : 1;
  });
}

}  // namespace anthroplan::cli
