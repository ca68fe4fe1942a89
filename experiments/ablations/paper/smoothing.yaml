# Ablation (smoothing, paper profile): post-processing: none, shortcuts, shortcuts + NLopt (the default), OMPL's
# PathSimplifier, and PathSimplifier required to keep each link as far as NLopt keeps it at the least (the
# comparison at equal clearance).
# The shipped problems, the generated families (data/generated/), the first MotionBenchMaker Baxter
# problems of both sets, one seed, 10 s per run (make paper PROFILE=paper). About an hour on 2 cores for all
# eight cgroups ablations. One seed: the planner's own path does not depend on it (the seed
# seeds only the local repair and the smoothing's shortcut sampler), so the statistics are over problems.
format: anthroplan-sweep/1
name: smoothing-paper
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
  - {generated: data/generated/human_clutter-medium}
  - {generated: data/generated/human_aperture-medium}
  - {generated: data/generated/human_low_beam-medium}
  - {generated: data/generated/human_shelves-medium}
  - {generated: data/generated/bomb_clutter-medium}
  - {generated: data/generated/bomb_aperture-medium}
  - {generated: data/generated/bomb_shelves-medium}
  - {generated: data/generated/bomb_low_beam-medium}
  - {mbm: bookshelf_tall_both_arms_easy_baxter, first: 5}
  - {mbm: bookshelf_tall_both_arms_medium_baxter, first: 5}
planners: [cgroups]
settings:
  - {label: none, args: [--smooth, none]}
  - {label: shortcut, args: [--smooth, shortcut]}
  - {label: nlopt, args: [--smooth, nlopt]}
  - {label: ompl, args: [--smooth, ompl]}
  - {label: ompl-safety, args: [--smooth, ompl-safety]}
seeds: [1]
