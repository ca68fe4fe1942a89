// `anthroplan check` end to end: the shipped problems, and a corpus of broken inputs (tests/data/broken).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.h"

namespace anthroplan {
namespace {

struct CommandRun {
  int exit_code = -1;
  bool signalled = false;
  std::string out, err;
};

/// Runs the anthroplan binary with `args` (a shell word list) in `cwd`.
CommandRun run_anthroplan(const std::string& args, const std::string& cwd) {
  test::TempDir tmp;
  const std::string out = tmp.path() + "/out", err = tmp.path() + "/err";
  const std::string cmd = "cd '" + cwd + "' && '" ANTHROPLAN_BINARY "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

struct Case {
  std::string args;
  int expected_exit;
  std::string substring;
};

std::vector<Case> read_manifest(const std::string& path) {
  std::ifstream in(path);
  std::vector<Case> cases;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ls(line);
    Case c;
    std::string code;
    std::getline(ls, c.args, '\t');
    std::getline(ls, code, '\t');
    std::getline(ls, c.substring);
    c.expected_exit = std::stoi(code);
    cases.push_back(c);
  }
  return cases;
}

TEST(CheckCommand, BrokenInputsGiveAClearErrorAndExitTwoNeverACrash) {
  const auto cases = read_manifest(test::kTestData + "/broken/manifest.tsv");
  ASSERT_GE(cases.size(), 40u);
  int broken = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const CommandRun r = run_anthroplan(c.args, test::kTestData);
    EXPECT_FALSE(r.signalled) << r.err;
    EXPECT_EQ(r.exit_code, c.expected_exit) << r.err;
    EXPECT_NE(r.err.find(c.substring), std::string::npos) << "stderr: " << r.err;
    broken += c.expected_exit == 2;
  }
  EXPECT_GE(broken, 40);
}

TEST(CheckCommand, EveryShippedProblemHasAValidStartAndGoal) {
  int problems = 0;
  for (const auto& path : test::shipped_problems()) {
    ++problems;
    const CommandRun r = run_anthroplan("check " + path.string(), test::kData);
    EXPECT_EQ(r.exit_code, 0) << path << "\n" << r.out << r.err;
  }
  EXPECT_GE(problems, 8);
}

TEST(PlanCommand, WritesACertifiedResultRecordAndNothingOnBadInput) {
  test::TempDir dir;
  const std::string out = dir.path() + "/r.json";
  const CommandRun ok = run_anthroplan("plan " + test::kData + "/problems/bomb_robot_simple.yaml -o " + out +
                                           " --search cells --evaluation lazy --quiet", test::kData);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  std::ifstream in(out);
  const std::string record((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* field : {"\"format\":\"anthroplan-result/1\"", "\"status\":\"solved\"", "\"certified\":true",
                            "\"joint_names\":[\"base_x\",\"base_y\",\"base_yaw\"", "\"evaluation\":\"lazy\"",
                            "\"smooth\":\"nlopt\"", "\"method\":\"nlopt\"", "\"optimizer_stop\":", "\"raw_metrics\":{\"length_rad\":",
                            "\"smoothness\":", "\"duration_s\":", "\"reversals\":"})
    EXPECT_NE(record.find(field), std::string::npos) << field;
  // Certified, continuously or (where the motion bound cannot decide a piece) at the discrete step.
  EXPECT_TRUE(record.find("\"certificate\":\"continuous\"") != std::string::npos ||
              record.find("\"certificate\":\"discrete\"") != std::string::npos);
  const std::string bad = dir.path() + "/bad.json";
  for (const char* option : {"--resolution x", "--smooth spline", "--safety-distance -1", "--smoothing-algorithm newton",
                             "--repair maybe", "--repair-budget -1", "--repair-budget 2.5", "--block-classification 1",
                             "--lookahead yes", "--first-group-linkage torso", "--time-limit 0", "--time-limit -1",
                             "--backtracks -1", "--threads -2", "--threads 100000", "--clearance 17",
                             "--clearance 46341", "--certify-step 1e-9", "--certify-step 2", "--branch-order ''",
                             "--branch-order right_arm,right_arm", "--branch-order right_arm,", "--evaluation lazy",
                             "--seed 1 --seed 2", "-o other.json", "second_problem.yaml"})
    EXPECT_EQ(run_anthroplan("plan " + test::kData + "/problems/bomb_robot_simple.yaml -o " + bad + " " + option,
                             test::kData).exit_code, 2) << option;
  EXPECT_EQ(run_anthroplan("plan " + test::kTestData + "/broken/problem_unknown_key/problem.yaml -o " + bad,
                           test::kData).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(bad));
  EXPECT_EQ(run_anthroplan("plan " + test::kData + "/problems/bomb_robot_simple.yaml", test::kData).exit_code, 2);
  // A directory as the result file: refused before planning, nothing written beside it.
  const CommandRun to_dir = run_anthroplan("plan " + test::kData + "/problems/human_simple.yaml -o " + dir.path(), test::kData);
  EXPECT_EQ(to_dir.exit_code, 2);
  EXPECT_NE(to_dir.err.find("is a directory"), std::string::npos) << to_dir.err;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(dir.path()).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(std::filesystem::path(dir.path()).filename().string() + ".tmp"),
              std::string::npos) << entry.path();
}

TEST(PlanCommand, NeverWritesOverItsInputsOrIntoWhatIsNotAPlainFile) {
  test::TempDir dir;
  namespace fs = std::filesystem;
  const std::string problem = dir.path() + "/problem.yaml";
  fs::copy_file(test::kData + "/problems/human_simple.yaml", problem);
  // human_simple.yaml names its figure and scene relative to data/problems/.
  std::string text;
  {
    std::ifstream in(problem);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  for (const std::string key : {"../figures/", "../scenes/"})
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1))
      text.replace(at, key.size(), test::kData + "/" + key.substr(3));
  std::ofstream(problem) << text;
  // The problem file as the result: refused, the problem left as it was.
  const CommandRun in_place = run_anthroplan("plan " + problem + " -o " + problem + " --quiet", dir.path());
  EXPECT_EQ(in_place.exit_code, 2) << in_place.err;
  EXPECT_NE(in_place.err.find("is an input"), std::string::npos) << in_place.err;
  std::ifstream again(problem);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(again), std::istreambuf_iterator<char>()), text);
  // A FIFO: refused before planning, still a FIFO.
  const std::string fifo = dir.path() + "/fifo";
  ASSERT_EQ(std::system(("mkfifo '" + fifo + "'").c_str()), 0);
  const CommandRun to_fifo = run_anthroplan("plan " + problem + " -o " + fifo + " --quiet", dir.path());
  EXPECT_EQ(to_fifo.exit_code, 2) << to_fifo.err;
  EXPECT_NE(to_fifo.err.find("not a regular file"), std::string::npos) << to_fifo.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A symbolic link: written through, the link kept.
  const std::string target = dir.path() + "/target.json", link = dir.path() + "/link.json";
  std::ofstream(target) << "old\n";
  fs::create_symlink(target, link);
  const CommandRun through = run_anthroplan("plan " + problem + " -o " + link + " --quiet --smooth none", dir.path());
  EXPECT_EQ(through.exit_code, 0) << through.err;
  EXPECT_TRUE(fs::is_symlink(link));
  std::ifstream record(target);
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(record), std::istreambuf_iterator<char>()).find("\"status\":\"solved\""),
            std::string::npos);
}

TEST(PlanCommand, OmplRunsAreRepeatableWithTheSameSeed) {
  test::TempDir dir;
  // OMPL's planner, and OMPL's simplifier on our planner's path (on box_reach its result depends on the seed;
  // seed 8's is certified and kept), plain and keeping the smoother's clearance: each run twice, each run its
  // own process.
  for (const std::string options :
       {"--planner ompl:RRTConnect --seed 7 --smooth none", "--seed 8 --smooth ompl", "--seed 8 --smooth ompl-safety"}) {
    SCOPED_TRACE(options);
    std::string records[2];
    for (int k = 0; k < 2; ++k) {
      const std::string out = dir.path() + "/ompl" + std::to_string(k) + ".json";
      const CommandRun run = run_anthroplan("plan " + test::kData + "/problems/box_reach.yaml -o " + out + " " +
                                                options + " --quiet", test::kData);
      EXPECT_EQ(run.exit_code, 0) << run.err;
      std::ifstream in(out);
      records[k].assign((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
    const std::string expected = options.find("--planner") == 0       ? "\"planner\":\"ompl:RRTConnect\""
                                 : options.find("ompl-safety") != std::string::npos ? "\"method\":\"ompl:PathSimplifier-safety"
                                                                                    : "\"method\":\"ompl:PathSimplifier\"";
    EXPECT_NE(records[0].find(expected), std::string::npos);
    const auto points = [](const std::string& r) { return r.substr(r.find("\"joint_trajectory\"")); };
    EXPECT_EQ(points(records[0]), points(records[1]));
  }
  EXPECT_EQ(run_anthroplan("plan " + test::kData + "/problems/human_simple.yaml -o " + dir.path() + "/x.json --planner ompl:Magic",
                           test::kData).exit_code, 2);
}

TEST(CheckCommand, BadCommandLinesExitTwo) {
  EXPECT_EQ(run_anthroplan("", test::kTestData).exit_code, 2);
  EXPECT_EQ(run_anthroplan("frobnicate", test::kTestData).exit_code, 2);
  EXPECT_EQ(run_anthroplan("check", test::kTestData).exit_code, 2);
  EXPECT_EQ(run_anthroplan("check --urdf x.urdf", test::kTestData).exit_code, 2);
  EXPECT_EQ(run_anthroplan("check broken/ok/problem.yaml --bogus", test::kTestData).exit_code, 2);
  EXPECT_EQ(run_anthroplan("check --help", test::kTestData).exit_code, 0);
  const CommandRun detour = run_anthroplan("plan broken/ok/problem.yaml -o /dev/null --clearance-detour 0.5", test::kTestData);
  EXPECT_EQ(detour.exit_code, 2);
  EXPECT_NE(detour.err.find("--clearance-detour must be 0 (off) or at least 1"), std::string::npos) << detour.err;
}

TEST(CheckCommand, ValidMotionBenchMakerProblemPrintsFigureObstaclesAndClearance) {
  const std::string dir = ANTHROPLAN_MBM_DIR "/problems/bookshelf_tall_both_arms_easy_baxter/";
  const CommandRun r = run_anthroplan("check --urdf " + test::kBaxterMbmUrdf + " --srdf " + test::kBaxterSrdf + " --scene " +
                                   dir + "scene0001.yaml --request " + dir + "request0001.yaml",
                               test::kTestData);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("14 DOF"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shelf_bottom"), std::string::npos);
  EXPECT_NE(r.out.find("start   valid"), std::string::npos);
  EXPECT_NE(r.out.find("clearance"), std::string::npos);
  EXPECT_NE(r.err.find("ignoring joints"), std::string::npos);  // head_pan and the gripper joints
}

TEST(CheckCommand, PlainBaxterGrippersPutAFingerInTheShelfWhereTheBenchmarkGrippersDoNot) {
  // ../shared/external/README.md: with baxter.urdf about 7% of the benchmark's goals put a finger inside a
  // shelf wall (the r-finger tip box is mirrored); with baxter_mbm.urdf every start and goal is free.
  const std::string dir = ANTHROPLAN_MBM_DIR "/problems/bookshelf_tall_both_arms_easy_baxter/";
  const std::string problem = " --srdf " + test::kBaxterSrdf + " --scene " + dir + "scene0035.yaml --request " + dir +
                              "request0035.yaml";
  const CommandRun plain = run_anthroplan("check --urdf " + test::kBaxterUrdf + problem, test::kTestData);
  EXPECT_EQ(plain.exit_code, 1);
  EXPECT_NE(plain.out.find("in collision: r_gripper_r_finger - obstacle 'side_left'"), std::string::npos) << plain.out;
  const CommandRun mbm = run_anthroplan("check --urdf " + test::kBaxterMbmUrdf + problem, test::kTestData);
  EXPECT_EQ(mbm.exit_code, 0) << mbm.out;
}

TEST(CheckCommand, AGoalInCollisionExitsOneAndNamesThePair) {
  test::TempDir dir;
  const std::string ok = test::kTestData + "/broken/ok/";
  dir.file("scene.yaml", "world:\n  collision_objects:\n    - id: post\n      primitives: [{type: box, dimensions: [0.2, 0.2, 3]}]\n"
                         "      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]\n");
  const std::string problem = dir.file("p.yaml", "format: anthroplan-problem/1\nfigure: " + ok + "arm.urdf\nscene: scene.yaml\n"
                                                 "start: {j1: 0.1}\ngoal: {j1: 1.0}\n");
  const CommandRun r = run_anthroplan("check " + problem, test::kTestData);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("INVALID"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obstacle 'post'"), std::string::npos) << r.out;
}

TEST(VerifyCommand, ConfirmsAPlannedRecordAndRefutesOneCutThroughTheShelf) {
  test::TempDir dir;
  const std::string record_path = dir.path() + "/r.json";
  const CommandRun plan = run_anthroplan("plan problems/human_clutter.yaml -o " + record_path + " --quiet", test::kData);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const CommandRun ok = run_anthroplan("verify " + record_path, test::kData);
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  for (const char* line : {"starts at the start", "ends at the goal", "within the joint limits", "collision-free",
                           "(the record: ", "\nverified\n"})
    EXPECT_NE(ok.out.find(line), std::string::npos) << line << "\n" << ok.out;
  // The same record run again on one thread, at a finer step, with its problem named: the same verdict.
  EXPECT_EQ(run_anthroplan("verify " + record_path + " problems/human_clutter.yaml --threads 1 --step 0.005",
                           test::kData).exit_code, 0);

  std::ifstream in(record_path);
  const std::string record((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.path() + "/" + name) << text;
    return dir.path() + "/" + name;
  };
  // The trajectory replaced by the straight motion from its first point to its last: through a shelf board.
  const std::string key = "{\"positions\":[";
  const size_t points = record.find("\"points\":[");
  const size_t first = record.find(key, points), last = record.rfind(key);
  ASSERT_TRUE(points != std::string::npos && first != std::string::npos && last > first);
  auto positions = [&](size_t at) { return record.substr(at, record.find(']', at) + 1 - at); };
  const size_t end = record.find("}]", last) + 2;
  const std::string straight = record.substr(0, points) + "\"points\":[" + positions(first) + ",\"time_from_start\":0}," +
                               positions(last) + ",\"time_from_start\":1}]" + record.substr(end);
  const CommandRun cut = run_anthroplan("verify " + write("straight.json", straight) + " problems/human_clutter.yaml",
                                        test::kData);
  EXPECT_EQ(cut.exit_code, 1) << cut.out << cut.err;
  for (const char* line : {"NOT collision-free", "between points 0 and 1", "shelf", "NOT what the record says",
                           "\nNOT verified\n"})
    EXPECT_NE(cut.out.find(line), std::string::npos) << line << "\n" << cut.out;

  // A record that claims no trajectory, and bad command lines: bad input.
  std::string unsolved = record;
  unsolved.replace(unsolved.find("\"status\":\"solved\""), 17, "\"status\":\"timeout\"");
  const CommandRun none = run_anthroplan("verify " + write("unsolved.json", unsolved), test::kData);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("not solved (status timeout)"), std::string::npos) << none.err;
  for (const char* options : {"--step 0", "--step -1", "--step x", "--step 1e308", "--threads -1", "--frames 2", ""})
    EXPECT_EQ(run_anthroplan(std::string("verify ") + (*options ? record_path + " " + options : std::string()),
                             test::kData).exit_code, 2) << options;
  EXPECT_EQ(run_anthroplan("verify " + dir.path() + "/missing.json", test::kData).exit_code, 2);

  // Broken records (found by fuzzing): bad input, named; never an unbounded parse or a claim left unchecked.
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = record;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const size_t length_at = record.find("\"length_rad\":") + 13;
  const std::string length_value = record.substr(length_at, record.find(',', length_at) - length_at);
  const std::pair<std::string, std::string> broken[] = {
      {edited("\"status\":\"solved\"", "\"status\":\"solved\",\"status\":\"no_path\""), "duplicate key 'status'"},
      {record.substr(0, record.rfind('}') + 1) + ",", "text after the end of the document"},
      {record + "---\n{\"format\": 1}\n", "a second YAML document"},
      {edited("\"length_rad\":", "\"length_radd\":"), "metrics: missing key 'length_rad'"},
      {edited("\"status\":\"solved\"", "\"status\":\"bogus\""), "status 'bogus': expected solved"},
      {edited("\"length_rad\":" + length_value, "\"length_rad\":\"" + length_value + "\""), "is a quoted string"},
      {edited("\"joint_trajectory\":{", "\"joint_trajectory\":1,\"x\":{"), "joint_trajectory: expected a map"}};
  int k = 0;
  for (const auto& [text, message] : broken) {
    const CommandRun r = run_anthroplan("verify " + write("broken" + std::to_string(k++) + ".json", text) +
                                            " problems/human_clutter.yaml", test::kData);
    EXPECT_EQ(r.exit_code, 2) << message << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  // A point far outside the limits: refuted (exit 1) without replaying ten billion configurations.
  const size_t second = record.find(key, first + 1) + key.size();
  const CommandRun far = run_anthroplan(
      "verify " + write("far.json", record.substr(0, second) + "1e10" + record.substr(record.find(',', second))) +
          " problems/human_clutter.yaml", test::kData);
  EXPECT_EQ(far.exit_code, 1) << far.err;
  EXPECT_NE(far.out.find("NOT within the joint limits"), std::string::npos) << far.out;
  EXPECT_NE(far.out.find("collisions not replayed"), std::string::npos) << far.out;
  // Render and export show such a motion as recorded, and say that it leaves the limits (base_x 0.8 m, beyond
  // 0.3 m).
  const std::string outside = write("outside.json", record.substr(0, second) + "0.8" + record.substr(record.find(',', second)));
  for (const std::string& command : {"render " + outside + " -o " + dir.path() + "/outside.png --frames 2 --size 64x48",
                                     "export " + outside + " --gltf " + dir.path() + "/outside.glb"}) {
    const CommandRun shown = run_anthroplan(command + " problems/human_clutter.yaml", test::kData);
    EXPECT_EQ(shown.exit_code, 0) << command << "\n" << shown.err;
    EXPECT_NE(shown.err.find("1 of "), std::string::npos) << shown.err;
    EXPECT_NE(shown.err.find("trajectory points lie outside the joint limits (the first, point 1: base_x by 0.5"),
              std::string::npos) << shown.err;
  }
  const CommandRun within = run_anthroplan("export " + record_path + " --gltf " + dir.path() + "/within.glb", test::kData);
  EXPECT_EQ(within.exit_code, 0) << within.err;
  EXPECT_EQ(within.err.find("outside the joint limits"), std::string::npos) << within.err;
}

}  // namespace
}  // namespace anthroplan
