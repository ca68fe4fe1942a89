# The generated families with ten seeds (make experiments PROFILE=families): the eight medium sets of
# data/generated/ (five problems each), anthroplan (the region search, and the lazy cell search as
# cgroups-lazy) against the OMPL planners that were ever the fastest on them in the paper profile (RRTConnect,
# PRM, KPIECE1), ten seeds, 10 s per run, the whole time to a certified path with smoothing. About 30 minutes
# on 2 cores. (LazyPRM, BiTRRT, RRTstar and QRRT are left out for time: experiments/scenes.yaml and the paper
# profile show them slower; the full profile runs them all.)
format: anthroplan-sweep/1
name: families
time_limit_s: 10
memory_limit_mb: 6000
problems:
  - {generated: data/generated/bomb_aperture-medium}
  - {generated: data/generated/bomb_clutter-medium}
  - {generated: data/generated/bomb_low_beam-medium}
  - {generated: data/generated/bomb_shelves-medium}
  - {generated: data/generated/human_aperture-medium}
  - {generated: data/generated/human_clutter-medium}
  - {generated: data/generated/human_low_beam-medium}
  - {generated: data/generated/human_shelves-medium}
planners:
  - cgroups
  - {name: cgroups-lazy, planner: cgroups, args: [--search, cells, --evaluation, lazy]}
  - ompl:RRTConnect
  - ompl:PRM
  - ompl:KPIECE1
settings:
  - {label: default, args: []}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
