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

/// An option's value as an integer or a finite number. @throws std::invalid_argument naming `option` otherwise.
int option_int(const std::string& option, const std::string& value);
double option_double(const std::string& option, const std::string& value);

/// Runs a command's body: prints `help` and returns 0 for -h/--help; turns bad input (InputError,
/// std::invalid_argument) and other failures into a message "anthroplan NAME: ..." and exit code 2.
int run_command(const char* name, const char* help, const std::vector<std::string>& args,
                const std::function<int()>& body);

}  // namespace anthroplan::cli
