# The generated families (data/generated/, five medium problems each): anthroplan (the paper's region search,
# and the cell search with lazy evaluation as cgroups-lazy) against OMPL's RRTConnect, KPIECE1 and the
# multilevel QRRT, one seed, 10 s per run (make experiments PROFILE=generated). About 20 min on 2 cores.
format: anthroplan-sweep/1
name: generated
time_limit_s: 10
memory_limit_mb: 4000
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
  - ompl:KPIECE1
  - ompl:QRRT
settings:
  - {label: default, args: [--smooth, none]}
seeds: [1]
