#pragma once
// Shared set-up of the benchmarks: figures in their scenes and fixed sets of configurations.
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "core/rng.h"
#include "scene/problem.h"

namespace anthroplan::bench {

struct Scenario {
  Problem problem;
  std::unique_ptr<CollisionWorld> world;
  std::vector<Eigen::VectorXd> random;  ///< uniform in the joint limits
  std::vector<Eigen::VectorXd> valid;   ///< uniform, kept when collision-free (exact)
  /// The full query's two halves: every link against the environment; every self pair.
  CollisionQuery environment_only, self_only;
};

inline Scenario make_scenario(Problem problem, int count, uint64_t seed) {
  Scenario s;
  s.problem = std::move(problem);
  s.world = std::make_unique<CollisionWorld>(*s.problem.figure, s.problem.scene.environment, s.problem.scene.allowed);
  s.world->prepare();
  s.environment_only = s.world->make_query(s.world->full_query().environment_links(), {});
  s.self_only = s.world->make_query({}, s.world->full_query().self_pairs());
  Rng rng(seed);
  FigureState state;
  while (static_cast<int>(s.random.size()) < count || static_cast<int>(s.valid.size()) < count) {
    Eigen::VectorXd q = s.problem.figure->random_configuration(rng);
    forward_kinematics(*s.problem.figure, q, state);
    const bool free = !s.world->in_collision_exact(state, s.world->full_query());
    if (static_cast<int>(s.random.size()) < count) s.random.push_back(q);
    if (free && static_cast<int>(s.valid.size()) < count) s.valid.push_back(q);
  }
  // Warm-up: the distance fields compute their bricks where first queried; do that before timing.
  for (const auto* set : {&s.random, &s.valid})
    for (const auto& q : *set) {
      forward_kinematics(*s.problem.figure, q, state);
      s.world->in_collision(state, s.world->full_query());
    }
  return s;
}

}  // namespace anthroplan::bench
