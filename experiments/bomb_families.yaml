# The four bomb families of experiments/families.yaml alone (make experiments PROFILE=bomb_families): the medium
# sets of data/generated/ for bomb_robot.urdf (five problems each), anthroplan with the lazy cell search (its
# faster search there) against RRTConnect, PRM and KPIECE1, ten seeds, 10 s per run, the whole time to a
# certified path with smoothing. 800 runs, about 10 minutes on 2 cores: the quick check of where anthroplan
# stands against OMPL on the families where it is nearest (docs/measurements.md).
format: anthroplan-sweep/1
name: bomb_families
time_limit_s: 10
memory_limit_mb: 6000
problems:
  - {generated: data/generated/bomb_aperture-medium}
  - {generated: data/generated/bomb_clutter-medium}
  - {generated: data/generated/bomb_low_beam-medium}
  - {generated: data/generated/bomb_shelves-medium}
planners:
  - {name: cgroups-lazy, planner: cgroups, args: [--search, cells, --evaluation, lazy]}
  - ompl:RRTConnect
  - ompl:PRM
  - ompl:KPIECE1
settings:
  - {label: default, args: []}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
