# The full profile (make experiments PROFILE=full): every shipped problem, the first 100 MotionBenchMaker
# Baxter problems of each set and the eight generated families (data/generated/), anthroplan (the region
# search, and the lazy cell search as cgroups-lazy) against every OMPL planner, ten seeds, 30 s per run:
# 22,410 runs. About two days on 2 cores (most OMPL runs on MotionBenchMaker use their whole 30 s: the mbm
# profile's 10 s runs solved 39 of 560); a cluster through the Slurm profile (workflow/README.md) is the way.
format: anthroplan-sweep/1
name: full
time_limit_s: 30
memory_limit_mb: 6000
problems:
  - data/problems/human_simple.yaml
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_simple.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/bomb_robot_clutter_paper_groups.yaml
  - data/problems/two_apertures.yaml
  - data/problems/box_reach.yaml
  - data/problems/human48_two_apertures.yaml
  - data/problems/three_doorways.yaml
  - {mbm: bookshelf_tall_both_arms_easy_baxter, first: 100}
  - {mbm: bookshelf_tall_both_arms_medium_baxter, first: 100}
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
  - ompl:LazyPRM
  - ompl:KPIECE1
  - ompl:BiTRRT
  - ompl:RRTstar
  - ompl:QRRT
settings:
  - {label: default, args: []}
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
