#pragma once
/// Command-line options shared by the commands that load a problem: PROBLEM.yaml, or
/// --urdf U [--srdf S] --scene SCENE.yaml --request REQUEST.yaml, and --package-path DIR.
#include <functional>
#include <string>
#include <vector>

#include "scene/problem.h"

namespace anthroplan::cli {

struct ProblemOptions {
  std::string problem, urdf, srdf, scene, request;
  std::vector<std::string> package_paths;

  /// Consumes args[i] (and its value) when it is one of these options or the positional problem file;
  /// returns false when args[i] is not. @throws std::invalid_argument for a missing value.
  bool consume(const std::vector<std::string>& args, size_t& i);
  /// @throws std::invalid_argument when neither or both ways of naming a problem are given.
  void validate() const;
  /// The label a result record gives the problem.
  std::string label() const { return problem.empty() ? request : problem; }
  Problem load() const;
};

/// The largest clearance variable (cells) and thread count the commands take: a clearance ball of 16 cells
/// already spans 33 cells an axis (the finest grid has 512), and a thread per core is what helps.
constexpr int kMaxClearanceCells = 16;
constexpr int kMaxThreads = 256;

/// Writing `output` would replace one of the files `problem` was read from (or `also`, e.g. a record read):
/// @throws std::invalid_argument naming both. Files that do not exist yet are no input.
void refuse_input_as_output(const std::string& output, const Problem& problem, const std::vector<std::string>& also = {});

/// An option's value as an integer or a finite number. @throws std::invalid_argument naming `option` otherwise.
int option_int(const std::string& option, const std::string& value);
double option_double(const std::string& option, const std::string& value);

/// Runs a command's body: prints `help` and returns 0 for -h/--help; an option given twice (but
/// --package-path, which adds up; -o and --output are one) is bad input; turns bad input (InputError,
/// std::invalid_argument) and other failures into a message "anthroplan NAME: ..." and exit code 2, and
/// running out of memory into exit code 3.
int run_command(const char* name, const char* help, const std::vector<std::string>& args,
                const std::function<int()>& body);

}  // namespace anthroplan::cli
