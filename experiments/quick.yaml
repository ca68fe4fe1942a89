# The quick profile (make experiments): the shipped problems (the paper-groups variant aside) and two
# MotionBenchMaker Baxter problems,
# anthroplan (region search, and the lazy cell search as cgroups-lazy) against OMPL's RRTConnect and KPIECE1,
# two seeds, 10 s per run. A few minutes on 2 cores.
format: anthroplan-sweep/1
name: quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_simple.yaml
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_simple.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
  - data/problems/box_reach.yaml
  - data/problems/human48_two_apertures.yaml
  - {mbm: bookshelf_tall_both_arms_easy_baxter, first: 2}
planners:
  - cgroups
  - {name: cgroups-lazy, planner: cgroups, args: [--search, cells, --evaluation, lazy]}
  - ompl:RRTConnect
  - ompl:KPIECE1
settings:
  - {label: default, args: []}
seeds: [1, 2]
