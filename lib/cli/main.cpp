/// The anthroplan command: `anthroplan <command> [options]`.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/check_command.h"
#include "cli/motion_commands.h"
#include "cli/plan_command.h"

namespace {

void usage(std::ostream& out) {
  out << "usage: anthroplan <command> [options]\n\n"
         "commands:\n"
         "  check PROBLEM.yaml                      is the problem's start and goal valid?\n"
         "  check --urdf U [--srdf S] --scene SCENE.yaml --request REQUEST.yaml\n"
         "                                          the same for a published problem set\n"
         "  plan PROBLEM.yaml -o RESULT.json        plan with the Cspace-group planner, write the result record\n"
         "  render RESULT.json -o FILM.png          a filmstrip of the motion in its scene (ray-traced)\n"
         "  export RESULT.json --gltf OUT.glb       the motion as an animated glTF 2.0 binary\n"
         "  verify RESULT.json                      replay a solved record with the exact backend: collision-free,\n"
         "                                          within the limits, from the start to the goal?\n\n"
         "Run 'anthroplan <command> --help' for a command's options.\n"
         "Exit status: 0 success, 1 a negative answer (invalid start/goal, a claim that does not hold), 2 bad input, 3 out of memory.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help") {
    usage(std::cout);
    return 0;
  }
  if (command == "check") return anthroplan::cli::check_command(args);
  if (command == "plan") return anthroplan::cli::plan_command(args);
  if (command == "render") return anthroplan::cli::render_command(args);
  if (command == "export") return anthroplan::cli::export_command(args);
  if (command == "verify") return anthroplan::cli::verify_command(args);
  std::cerr << "anthroplan: unknown command '" << command << "'\n";
  usage(std::cerr);
  return 2;
}
