#include "cli/problem_options.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <iostream>
#include <new>
#include <stdexcept>

#include "core/error.h"

namespace anthroplan::cli {

bool ProblemOptions::consume(const std::vector<std::string>& args, size_t& i) {
  const std::string& a = args[i];
  auto value = [&](std::string& into) {
    if (i + 1 >= args.size()) throw std::invalid_argument("option " + a + " needs a value");
    into = args[++i];
  };
  if (a == "--urdf") value(urdf);
  else if (a == "--srdf") value(srdf);
  else if (a == "--scene") value(scene);
  else if (a == "--request") value(request);
  else if (a == "--package-path") {
    std::string p;
    value(p);
    package_paths.push_back(p);
  } else if (!a.empty() && a[0] != '-' && problem.empty()) problem = a;
  else return false;
  return true;
}

void ProblemOptions::validate() const {
  if (problem.empty() == urdf.empty()) throw std::invalid_argument("give either PROBLEM.yaml or --urdf/--scene/--request");
  if (!urdf.empty() && (scene.empty() || request.empty())) throw std::invalid_argument("--urdf needs --scene and --request");
  if (!problem.empty() && (!srdf.empty() || !scene.empty() || !request.empty()))
    throw std::invalid_argument("--srdf/--scene/--request go with --urdf, not with a problem file");
}

Problem ProblemOptions::load() const {
  if (!problem.empty()) return load_problem(problem, package_paths);
  FigureSource fs;
  fs.urdf_path = urdf;
  fs.srdf_path = srdf;
  fs.package_paths = package_paths;
  return assemble_problem(fs, scene, request);
}

int option_int(const std::string& opt, const std::string& v) {
  size_t pos = 0;
  int x = 0;
  try {
    x = std::stoi(v, &pos);
  } catch (const std::exception&) {
    pos = 0;
  }
  if (pos != v.size() || v.empty()) throw std::invalid_argument(opt + " expects an integer, got '" + v + "'");
  return x;
}

double option_double(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(x)) throw std::invalid_argument(opt + " expects a number, got '" + v + "'");
  return x;
}

void refuse_input_as_output(const std::string& output, const Problem& problem, const std::vector<std::string>& also) {
  namespace fs = std::filesystem;
  std::vector<std::string> inputs = {problem.source, problem.figure_source.urdf_path, problem.figure_source.srdf_path,
                                     problem.scene_path, problem.request_path, problem.groups_path};
  inputs.insert(inputs.end(), also.begin(), also.end());
  std::error_code error;
  if (!fs::exists(output, error)) return;
  for (const std::string& input : inputs)
    if (!input.empty() && fs::equivalent(output, input, error))
      throw std::invalid_argument("the output " + output + " is an input (" + input + "): choose another path");
}

int run_command(const char* name, const char* help, const std::vector<std::string>& args,
                const std::function<int()>& body) {
  for (const auto& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << help;
      return 0;
    }
  try {
    std::set<std::string> seen;
    for (const auto& a : args) {
      if (a.rfind("--", 0) != 0 && a != "-o") continue;
      const std::string option = a == "-o" ? "--output" : a;
      if (option != "--package-path" && !seen.insert(option).second)
        throw std::invalid_argument("option " + a + " given twice");
    }
    return body();
  } catch (const InputError& e) {
    std::cerr << "anthroplan " << name << ": " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "anthroplan " << name << ": " << e.what() << "\n" << help;
  } catch (const std::bad_alloc&) {  // not bad input: the machine (or a memory limit) ran out
    std::cerr << "anthroplan " << name << ": out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "anthroplan " << name << ": " << e.what() << "\n";
  }
  return 2;
}

}  // namespace anthroplan::cli
