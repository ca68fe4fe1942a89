#include "cli/plan_command.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/problem_options.h"
#include "core/error.h"
#include "baselines/ompl_planner.h"
#include "io/cspace_dump.h"
#include "io/result_record.h"
#include "smoothing/smooth_plan.h"
#include "planner/planner.h"

namespace anthroplan::cli {

namespace {

const char* kHelp =
    "usage: anthroplan plan PROBLEM.yaml -o RESULT.json [options]\n"
    "       anthroplan plan --urdf U [--srdf S] --scene SCENE.yaml --request REQUEST.yaml -o RESULT.json [options]\n\n"
    "Plans with the Cspace-group planner (or an OMPL baseline), smooths, certifies and writes the result\n"
    "record (FORMATS.md).\n"
    "Options:\n"
    "  -o, --output FILE          result record (JSON); required\n"
    "  --planner P                cgroups (default: the Cspace-group planner) or ompl:NAME, NAME one of\n"
    "                             RRTConnect, PRM, LazyPRM, KPIECE1, BiTRRT, RRTstar, QRRT (same checker,\n"
    "                             certificate; QRRT's levels are the grouping's branches)\n"
    "  --joints-per-group N       1, 2 or 3 (default 2)\n"
    "  --resolution N             cells per axis of every group grid (default 32)\n"
    "  --clearance N              the clearance variable, in cells (default 2; relaxed when needed)\n"
    "  --clearance-detour F       cell search: a path keeping the clearance more than F times as long as the\n"
    "                             path at one cell less takes that one (default 1.5; 0: off)\n"
    "  --parameter P              nontemporal (default) or temporal\n"
    "  --search S                 regions (default: region graph A*) or cells (cell A*)\n"
    "  --evaluation E             eager (default: full slices) or lazy (cells the search reaches; with --search cells)\n"
    "  --branch-order A,B,...     default right_arm,left_arm,head,right_leg,left_leg\n"
    "  --backtracks N             backtracking budget (default 12)\n"
    "  --first-group-linkage L    what the base group checks (the paper's Figure 3): own_links (default),\n"
    "                             full_torso, upright_thickness, minimum_dimension\n"
    "  --lookahead on|off         also check later groups' links on their straight start-goal line (default on)\n"
    "  --lookahead-budget F       a lookahead guess gives up after classifying this fraction of its grid (at\n"
    "                             least 2,048 cells); 0: no budget (default 0)\n"
    "  --repair on|off            a group with no path takes its straight motion, and certificate failures are\n"
    "                             repaired locally by a seeded RRT-Connect (default on)\n"
    "  --repair-budget N          local repairs of one trajectory before the planner re-plans (default 32)\n"
    "  --replan-other-search on|off  re-plans after failed certificates also try the other search (lazy cells\n"
    "                             for regions, regions for cells) before finer grids (default on)\n"
    "  --block-classification on|off  settle blocks of cells at once by the motion bound (default on)\n"
    "  --direct-first on|off      first offer the straight start-goal motion to the certificate; when it\n"
    "                             passes, no group is searched (default on; off: the paper's groups alone)\n"
    "  --smooth M                 none, shortcut or nlopt (default): shortcuts, then NLopt over the waypoints;\n"
    "                             ompl: OMPL's PathSimplifier (the baseline); ompl-safety: the same, each\n"
    "                             link kept as far as nlopt keeps it at the least (--safety-distance, or\n"
    "                             less where the raw path came nearer): the comparison at equal clearance\n"
    "  --smoothing-algorithm A    gradient (default: CCSAQ, analytic gradients) or derivative_free (COBYLA)\n"
    "  --safety-distance X        clearance (m) the smoothed path keeps where the raw one had it (default 0.01)\n"
    "  --certify-step X           certification step, rad (default 0.01): the certificate refines clearances\n"
    "                             on pieces no longer than X and halves pieces it cannot prove down to X/64,\n"
    "                             where it checks discretely\n"
    "  --threads N                threads for eager classification (default 0: all cores)\n"
    "  --time-limit S             seconds (default 60)\n"
    "  --seed N                   seeds the local repair, the smoothing and OMPL (default 1; same seed, same\n"
    "                             result)\n"
    "  --package-path DIR         where package:// meshes are looked up (repeatable)\n"
    "  --dump-cspace DIR          write each group's Cspace as searched (forbidden cells, regions, region graph,\n"
    "                             path) to DIR/group_KK.json (io/cspace_dump.h); analysis/cspace_pictures.py\n"
    "                             draws them\n"
    "  --quiet                    no progress lines\n";

}  // namespace

namespace {

bool on_off(const std::string& option, const std::string& v) {
  if (v != "on" && v != "off") throw std::invalid_argument(option + " expects on or off, not '" + v + "'");
  return v == "on";
}

}  // namespace

int plan_command(const std::vector<std::string>& args) {
  return run_command("plan", kHelp, args, [&] {
    ProblemOptions po;
    PlannerSettings settings;
    SmoothingSettings smoothing;
    std::string planner = "cgroups";
    std::string dump_dir;          // --dump-cspace
    bool ompl_simplifier = false;  // --smooth ompl: OMPL's PathSimplifier, the baseline for ours
    bool ompl_keeps_safety = false;  // --smooth ompl-safety: the same, keeping what our smoother keeps
    std::string output;
    bool quiet = false;
    for (size_t i = 0; i < args.size(); ++i) {
      if (po.consume(args, i)) continue;
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) throw std::invalid_argument("option " + a + " needs a value");
        return args[++i];
      };
      if (a == "-o" || a == "--output") output = value();
      else if (a == "--joints-per-group") {
        settings.grouping.joints_per_group = option_int(a, value());
        if (settings.grouping.joints_per_group < 1 || settings.grouping.joints_per_group > 3)
          throw std::invalid_argument("--joints-per-group must be 1, 2 or 3");
      } else if (a == "--resolution") {
        settings.resolution = option_int(a, value());
        if (settings.resolution < 2 || settings.resolution > 512) throw std::invalid_argument("--resolution must be in 2..512");
      } else if (a == "--clearance") {
        settings.search.clearance_cells = option_int(a, value());
        if (settings.search.clearance_cells < 0 || settings.search.clearance_cells > kMaxClearanceCells)
          throw std::invalid_argument("--clearance must be in 0.." + std::to_string(kMaxClearanceCells) + " (cells)");
      } else if (a == "--clearance-detour") {
        settings.search.clearance_detour = option_double(a, value());
        if (!(settings.search.clearance_detour == 0 || settings.search.clearance_detour >= 1))
          throw std::invalid_argument("--clearance-detour must be 0 (off) or at least 1");
      } else if (a == "--parameter") {
        const std::string v = value();
        if (v != "temporal" && v != "nontemporal") throw std::invalid_argument("--parameter expects temporal or nontemporal");
        settings.search.temporal = v == "temporal";
      } else if (a == "--search") {
        const std::string v = value();
        if (v != "regions" && v != "cells") throw std::invalid_argument("--search expects regions or cells");
        settings.search.search = v == "regions" ? GroupSearchSettings::Search::regions : GroupSearchSettings::Search::cells;
      } else if (a == "--evaluation") {
        const std::string v = value();
        if (v != "eager" && v != "lazy") throw std::invalid_argument("--evaluation expects eager or lazy");
        settings.search.evaluation = v == "eager" ? GroupSearchSettings::Evaluation::eager : GroupSearchSettings::Evaluation::lazy;
      } else if (a == "--branch-order") {
        settings.grouping.branch_order.clear();
        const std::string list = value();
        std::istringstream in(list);
        std::string b;
        while (std::getline(in, b, ',')) {
          if (b != "right_arm" && b != "left_arm" && b != "head" && b != "right_leg" && b != "left_leg")
            throw std::invalid_argument("--branch-order: unknown branch '" + b + "' (right_arm, left_arm, head, right_leg, left_leg)");
          const auto& order = settings.grouping.branch_order;
          if (std::find(order.begin(), order.end(), b) != order.end())
            throw std::invalid_argument("--branch-order: branch '" + b + "' named twice");
          settings.grouping.branch_order.push_back(b);
        }
        if (settings.grouping.branch_order.empty() || list.back() == ',')
          throw std::invalid_argument("--branch-order expects branches separated by commas, e.g. left_arm,right_arm");
      } else if (a == "--first-group-linkage") {
        settings.first_group_linkage = parse_first_group_linkage(value());
      } else if (a == "--lookahead") settings.lookahead = on_off(a, value());
      else if (a == "--lookahead-budget") {
        settings.lookahead_cell_fraction = option_double(a, value());
        if (!(settings.lookahead_cell_fraction >= 0 && settings.lookahead_cell_fraction <= 1))
          throw std::invalid_argument("--lookahead-budget expects a fraction in [0, 1]");
      }
      else if (a == "--repair") settings.repair = on_off(a, value());
      else if (a == "--repair-budget") {
        settings.repair_budget = option_int(a, value());
        if (settings.repair_budget < 0) throw std::invalid_argument("--repair-budget must be >= 0");
      }
      else if (a == "--block-classification") settings.block_classification = on_off(a, value());
      else if (a == "--direct-first") settings.direct_first = on_off(a, value());
      else if (a == "--replan-other-search") settings.replan_other_search = on_off(a, value());
      else if (a == "--backtracks") {
        settings.backtrack_budget = option_int(a, value());
        if (settings.backtrack_budget < 0) throw std::invalid_argument("--backtracks must be >= 0");
      }
      else if (a == "--certify-step") {
        settings.certify_step = option_double(a, value());
        // Below 1e-4 rad the certificate's pieces (down to 1/64 of the step) outnumber what any time limit
        // allows on a whole-body path; above 1 rad a discrete check at the step proves nothing.
        if (!(settings.certify_step >= 1e-4 && settings.certify_step <= 1))
          throw std::invalid_argument("--certify-step must be in [0.0001, 1] (rad)");
      } else if (a == "--threads") {
        settings.search.threads = option_int(a, value());
        if (settings.search.threads < 0 || settings.search.threads > kMaxThreads)
          throw std::invalid_argument("--threads must be in 0.." + std::to_string(kMaxThreads) + " (0: all cores)");
      } else if (a == "--time-limit") {
        settings.time_limit_s = option_double(a, value());
        if (!(settings.time_limit_s > 0)) throw std::invalid_argument("--time-limit must be a positive number of seconds");
      }
      else if (a == "--seed") settings.seed = static_cast<uint64_t>(option_int(a, value()));
      else if (a == "--planner") {
        planner = value();
        bool known = planner == "cgroups";
        for (const auto& name : ompl_planner_names()) known = known || planner == "ompl:" + name;
        if (!known) {
          std::string names = "cgroups";
          for (const auto& name : ompl_planner_names()) names += ", ompl:" + name;
          throw std::invalid_argument("--planner: unknown planner '" + planner + "' (expected " + names + ")");
        }
      } else if (a == "--smooth") {
        const std::string v = value();
        if (v != "none" && v != "shortcut" && v != "nlopt" && v != "ompl" && v != "ompl-safety")
          throw std::invalid_argument("--smooth expects none, shortcut, nlopt, ompl or ompl-safety, not '" + v + "'");
        ompl_simplifier = v == "ompl" || v == "ompl-safety";
        ompl_keeps_safety = v == "ompl-safety";
        if (!ompl_simplifier) smoothing.method = parse_smoothing_method(v);
      }
      else if (a == "--smoothing-algorithm") {
        const std::string v = value();
        if (v != "gradient" && v != "derivative_free")
          throw std::invalid_argument("--smoothing-algorithm expects gradient or derivative_free, not '" + v + "'");
        smoothing.algorithm = v == "gradient" ? SmoothingSettings::Algorithm::gradient : SmoothingSettings::Algorithm::derivative_free;
      } else if (a == "--safety-distance") {
        smoothing.safety_distance_m = option_double(a, value());
        if (!(smoothing.safety_distance_m >= 0)) throw std::invalid_argument("--safety-distance must be >= 0");
      } else if (a == "--dump-cspace") dump_dir = value();
      else if (a == "--quiet") quiet = true;
      else if (!a.empty() && a[0] != '-') throw std::invalid_argument("unexpected argument '" + a + "' (the problem is " + po.problem + ")");
      else throw std::invalid_argument("unknown option '" + a + "'");
    }
    po.validate();
    if (settings.search.evaluation == GroupSearchSettings::Evaluation::lazy &&
        settings.search.search == GroupSearchSettings::Search::regions && !settings.search.temporal)
      throw std::invalid_argument("--evaluation lazy goes with --search cells (the region search decomposes the whole grid)");
    if (output.empty()) throw std::invalid_argument("-o RESULT.json is required");
    if (std::filesystem::is_directory(output))
      throw std::invalid_argument("-o " + output + ": is a directory (expected the result file's path)");
    if (std::filesystem::exists(output) && !std::filesystem::is_regular_file(output))
      throw std::invalid_argument("-o " + output + ": exists and is not a regular file (expected the result file's path)");
    const Problem problem = po.load();
    refuse_input_as_output(output, problem);
    for (const auto& w : problem.warnings) std::cerr << "warning: " << w << "\n";
    if (!quiet && isatty(STDERR_FILENO)) settings.progress = [](const std::string& line) { std::cerr << "  " << line << "\n"; };
    if (!dump_dir.empty()) {
      if (planner != "cgroups") throw std::invalid_argument("--dump-cspace is for the Cspace-group planner (cgroups)");
      namespace fs = std::filesystem;
      fs::create_directories(dump_dir);
      for (const auto& e : fs::directory_iterator(dump_dir))  // a previous plan's groups are not this one's
        if (e.path().filename().string().rfind("group_", 0) == 0 && e.path().extension() == ".json") fs::remove(e.path());
      settings.on_group_search = [&dump_dir, &problem](const GroupSnapshot& snap) {
        write_cspace_dump(dump_dir, *problem.figure, snap);
      };
    }
    const CollisionWorld world(*problem.figure, problem.scene.environment, problem.scene.allowed);
    PlanResult result;
    if (planner == "cgroups") {
      result = plan(problem, settings, world);
    } else {
      OmplSettings ompl;
      ompl.planner = planner.substr(5);
      ompl.time_limit_s = settings.time_limit_s;
      ompl.seed = settings.seed;
      ompl.certify_step = settings.certify_step;
      ompl.point_step = settings.playback_step;
      ompl.grouping = settings.grouping;
      if (settings.progress) settings.progress("planning with OMPL " + ompl.planner);
      result = plan_with_ompl(problem, ompl, world);
    }
    smoothing.seed = settings.seed;
    smoothing.max_point_step = settings.playback_step;
    if (settings.progress && result.status == "solved" && smoothing.method != SmoothingSettings::Method::none)
      settings.progress(std::string("smoothing (") + smoothing_method_name(smoothing.method) + ")");
    if (ompl_simplifier)
      apply_smoother(world, settings.certify_step,
                     ompl_keeps_safety ? "ompl:PathSimplifier-safety" : "ompl:PathSimplifier",
                     [&](const PathCertifier& c, const std::vector<Eigen::VectorXd>& t) {
                       return simplify_with_ompl(c, t, settings.playback_step, settings.seed,
                                                 ompl_keeps_safety ? smoothing.safety_distance_m : 0.0);
                     },
                     result);
    else
      smooth_plan(world, settings.certify_step, smoothing, result);
    write_file_atomically(output, result_record_json(problem, po.label(), settings, result, smoothing));
    if (!quiet)
      std::cout << problem.name << ": " << result.status << (result.certified ? " (certified)" : "") << " in "
                << result.time_total_s << " s, " << result.trajectory.size() << " points, " << result.backtracks
                << " backtracks" << (result.failure_reason.empty() ? "" : "; " + result.failure_reason) << "\n";
    return result.status == "solved" && result.certified ? 0 : 1;
  });
}

}  // namespace anthroplan::cli
