cmake_minimum_required(VERSION 3.22)
project(anthroplan VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# -Wno-restrict: GCC 12 reports false positives in std::string concatenation at -O3 (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter -Wno-restrict)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(NLopt REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# core: shared vocabulary (poses, errors, rng). Header-mostly.
add_library(anthroplan_core lib/core/error.cpp)
target_include_directories(anthroplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
target_link_libraries(anthroplan_core PUBLIC Eigen3::Eigen)

# geometry: shapes, meshes and their files, the exact CGAL backend (the only place that includes CGAL).
add_library(anthroplan_geometry lib/geometry/shape.cpp lib/geometry/mesh_io.cpp lib/geometry/exact_geometry.cpp)
target_link_libraries(anthroplan_geometry PUBLIC anthroplan_core PRIVATE CGAL::CGAL)

# model: figures from URDF/SRDF, forward kinematics, Jacobians.
add_library(anthroplan_model lib/model/figure.cpp lib/model/urdf_loader.cpp lib/model/kinematics.cpp)
target_link_libraries(anthroplan_model PUBLIC anthroplan_geometry PRIVATE PkgConfig::URDFDOM)

# collision: the collision world; exact and fast queries, clearance (the only place that includes Embree).
add_library(anthroplan_collision lib/collision/collision_world.cpp lib/collision/sphere_cover.cpp
  lib/collision/environment_geometry.cpp lib/collision/hull_separation.cpp
  lib/collision/motion_bound.cpp lib/collision/path_certificate.cpp lib/collision/ray_caster.cpp
  lib/collision/exact_replay.cpp)
target_link_libraries(anthroplan_collision PUBLIC anthroplan_model PRIVATE embree Threads::Threads)

# scene: environments, planning-scene / request / problem YAML.
add_library(anthroplan_scene lib/scene/yaml_reader.cpp lib/scene/planning_scene.cpp
  lib/scene/problem.cpp)
target_link_libraries(anthroplan_scene PUBLIC anthroplan_collision PRIVATE yaml-cpp)

# cspace: one Cspace group: grid, forbidden map, distance transform, regions, region graph, A*.
add_library(anthroplan_cspace lib/cspace/cspace_grid.cpp lib/cspace/group_search.cpp)
target_link_libraries(anthroplan_cspace PUBLIC anthroplan_core PRIVATE Threads::Threads)

# metrics: how good a trajectory is (lengths, clearance, smoothness, reversals, duration), for every planner.
add_library(anthroplan_metrics lib/metrics/path_metrics.cpp)
target_link_libraries(anthroplan_metrics PUBLIC anthroplan_collision PRIVATE Threads::Threads)

# planner: grouping scheme, sequential and control algorithms, parameter chain, playback, backtracking.
add_library(anthroplan_planner lib/planner/grouping.cpp lib/planner/planner.cpp lib/planner/local_repair.cpp)
target_link_libraries(anthroplan_planner PUBLIC anthroplan_scene anthroplan_cspace anthroplan_metrics)

# smoothing: shortcuts and the NLopt stage (the only place that includes NLopt).
add_library(anthroplan_smoothing lib/smoothing/smoothing.cpp lib/smoothing/smooth_plan.cpp)
target_link_libraries(anthroplan_smoothing PUBLIC anthroplan_planner PRIVATE NLopt::nlopt)

# baselines: OMPL's planners on the same figure, collision world, certificate and metrics (the only place that
# includes OMPL).
add_library(anthroplan_baselines lib/baselines/ompl_planner.cpp)
target_include_directories(anthroplan_baselines SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# libompl alone: the Boost libraries its config also lists are its own dependencies, not ours.
target_link_libraries(anthroplan_baselines PUBLIC anthroplan_smoothing PRIVATE $CACHE{OMPL_LIBRARIES})

# io: result records.
add_library(anthroplan_io lib/io/result_record.cpp lib/io/recorded_plan.cpp lib/io/gltf_export.cpp lib/io/render.cpp
  lib/io/cspace_dump.cpp)
target_link_libraries(anthroplan_io PUBLIC anthroplan_smoothing PRIVATE yaml-cpp TinyGLTF::TinyGLTF PkgConfig::STB
                      Threads::Threads)

# cli: the anthroplan command.
add_executable(anthroplan lib/cli/main.cpp lib/cli/problem_options.cpp lib/cli/check_command.cpp lib/cli/plan_command.cpp
  lib/cli/motion_commands.cpp)
target_link_libraries(anthroplan PRIVATE anthroplan_io anthroplan_baselines)

# The MotionBenchMaker problems ship as one archive; unpacked into the build tree for tests and benchmarks.
set(ANTHROPLAN_MBM_DIR ${CMAKE_BINARY_DIR}/mbm)
if(NOT EXISTS ${ANTHROPLAN_MBM_DIR}/problems)
  file(ARCHIVE_EXTRACT INPUT ${CMAKE_SOURCE_DIR}/data/external/baxter/mbm-bookshelf-tall-both-arms-easy-medium.tar.bz2
       DESTINATION ${ANTHROPLAN_MBM_DIR})
endif()

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
