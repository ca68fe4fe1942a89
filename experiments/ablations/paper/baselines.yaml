# Ablation (baselines, paper profile): anthroplan (defaults) against OMPL's planners on the same collision checker and certificate.
# The shipped problems, the generated families (data/generated/), the first MotionBenchMaker Baxter
# problems of both sets, three seeds, 10 s per run (the budget of the quick and generated profiles and of
# MotionBenchMaker's own comparisons), make paper PROFILE=paper. About half an hour on 2 cores.
format: anthroplan-sweep/1
name: baselines-paper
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
planners: [cgroups, "ompl:RRTConnect", "ompl:KPIECE1", "ompl:PRM", "ompl:QRRT"]
settings:
  - {label: default, args: []}
seeds: [1, 2, 3]
