#include "cli/motion_commands.h"

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "cli/problem_options.h"
#include "io/gltf_export.h"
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

struct Loaded {
  Problem problem;
  std::vector<Eigen::VectorXd> trajectory;
};

/// Reads the record (args[0]) and its problem; `more` consumes the command's own options.
Loaded load(const std::vector<std::string>& args, const std::function<bool(const std::vector<std::string>&, size_t&)>& more) {
  if (args.empty() || args[0].empty() || args[0][0] == '-') throw std::invalid_argument("expected RESULT.json first");
  ProblemOptions problem;
  for (size_t i = 1; i < args.size(); ++i) {
    if (more(args, i) || problem.consume(args, i)) continue;
    if (!args[i].empty() && args[i][0] == '-') throw std::invalid_argument("unknown option '" + args[i] + "'");
    throw std::invalid_argument("unexpected argument '" + args[i] + "'");
  }
  const RecordedPlan plan = read_result_record(args[0]);
  if (plan.points.empty())
    throw std::invalid_argument(args[0] + ": the record has no trajectory (status " + plan.status + "): nothing to show");
  if (problem.problem.empty() && problem.urdf.empty()) {
    namespace fs = std::filesystem;
    const fs::path named(plan.problem);
    const fs::path beside = fs::path(args[0]).parent_path() / named;
    problem.problem = fs::exists(named) || named.is_absolute() || !fs::exists(beside) ? named.string() : beside.string();
  }
  problem.validate();
  Loaded out{problem.load(), {}};
  out.trajectory = trajectory_for(plan, *out.problem.figure);
  return out;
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
    });
    if (out.empty()) throw std::invalid_argument("-o FILM.png is required");
    if (settings.at != -1.0 && (settings.at < 0.0 || settings.at > 1.0))
      throw std::invalid_argument("--at expects a number in [0, 1]");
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
    });
    if (out.empty()) throw std::invalid_argument("--gltf OUT.glb is required");
    const GltfSummary s = export_gltf(loaded.problem, loaded.trajectory, out);
    std::cout << out << ": " << s.link_nodes << " link nodes, " << s.obstacle_nodes << " obstacle nodes, "
              << s.keyframes << " keyframes over " << s.duration_s << " s\n";
    return 0;
  });
}

}  // namespace anthroplan::cli
