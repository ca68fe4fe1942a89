#pragma once
/// Command-line options shared by the commands that load a problem: PROBLEM.yaml, or
/// --urdf U [--srdf S] --scene SCENE.yaml --request REQUEST.yaml, and --package-path DIR.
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

}  // namespace anthroplan::cli
