# The MotionBenchMaker Baxter sets with ten seeds (make experiments PROFILE=mbm): the first four problems of
# the bookshelf easy and medium sets (both arms, baxter_mbm.urdf), anthroplan (the region search, and the lazy
# cell search as cgroups-lazy) against every OMPL planner of the comparison, ten seeds, 10 s per run, the whole
# time to a certified path with smoothing. About 50 minutes on 2 cores (most OMPL runs go to the limit). The
# full profile runs the first 100 of each set (hours).
format: anthroplan-sweep/1
name: mbm
time_limit_s: 10
memory_limit_mb: 6000
problems:
  - {mbm: bookshelf_tall_both_arms_easy_baxter, first: 4}
  - {mbm: bookshelf_tall_both_arms_medium_baxter, first: 4}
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
