# Ablation (linkage, paper profile): what the first (base) group checks: the paper's Figure 3 options.
# The shipped problems, the generated families (data/generated/), the first MotionBenchMaker Baxter
# problems of both sets, one seed, 10 s per run (make paper PROFILE=paper). About an hour on 2 cores for all
# eight cgroups ablations. One seed: the planner's own path does not depend on it (the seed
# seeds only the local repair and the smoothing's shortcut sampler), so the statistics are over problems.
# Mobile-base problems only: the Baxter problems have no base group.
format: anthroplan-sweep/1
name: linkage-paper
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
planners: [cgroups]
settings:
  - {label: own_links, args: [--first-group-linkage, own_links]}
  - {label: full_torso, args: [--first-group-linkage, full_torso]}
  - {label: upright_thickness, args: [--first-group-linkage, upright_thickness]}
  - {label: minimum_dimension, args: [--first-group-linkage, minimum_dimension]}
seeds: [1]
