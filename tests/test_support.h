#pragma once
// Small fixtures shared by the tests: paths, temporary files, random configurations.
#include <Eigen/Core>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/rng.h"
#include "model/figure.h"

namespace anthroplan::test {

inline const std::string kData = ANTHROPLAN_DATA_DIR;
inline const std::string kTestData = ANTHROPLAN_TEST_DATA_DIR;
inline const std::string kBaxterUrdf = kData + "/external/baxter/baxter.urdf";
inline const std::string kBaxterMbmUrdf = kData + "/external/baxter/baxter_mbm.urdf";
inline const std::string kBaxterSrdf = kData + "/external/baxter/baxter.srdf";
inline const std::string kHumanGazeboUrdf = kData + "/external/human-gazebo/humanSubject01_48dof.urdf";

/// The shipped problem files (data/problems/*.yaml), sorted.
inline std::vector<std::filesystem::path> shipped_problems() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(kData + "/problems"))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("anthroplan-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name, const std::string& contents) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << contents;
    return p.string();
  }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace anthroplan::test
