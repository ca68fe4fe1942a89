# The paper's scenes with ten seeds (make experiments PROFILE=scenes): the nine shipped problems, anthroplan
# (the region search, and the lazy cell search as cgroups-lazy) against every OMPL planner of the comparison,
# ten seeds, 10 s per run, the whole time to a certified path with smoothing. About 40 minutes on 2 cores
# (RRTstar, BiTRRT and LazyPRM mostly run to the limit).
format: anthroplan-sweep/1
name: scenes
time_limit_s: 10
memory_limit_mb: 6000
problems:
  - data/problems/human_simple.yaml
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_simple.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/bomb_robot_clutter_paper_groups.yaml
  - data/problems/two_apertures.yaml
  - data/problems/three_doorways.yaml
  - data/problems/box_reach.yaml
  - data/problems/human48_two_apertures.yaml
planners:
  - cgroups
  - {name: cgroups-lazy, planner: cgroups, args: [--search, cells, --evaluation, lazy]}
  - ompl:RRTConnect
  - ompl:PRM
  - ompl:LazyPRM
  - ompl:KPIECE1
  - ompl:BiTRRT
  - ompl:RRTstar
  - ompl:QRRT
settings:
  - {label: default, args: []}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
