# Ablation (baselines, quick profile): anthroplan (defaults) against OMPL's planners on the same collision checker and certificate.
# Five shipped problems (two of them open: bomb_robot_simple, box_reach), one seed, 10 s per run: a
# small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/baselines.yaml.
format: anthroplan-sweep/1
name: baselines-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
  - data/problems/bomb_robot_simple.yaml
  - data/problems/box_reach.yaml
planners: [cgroups, "ompl:RRTConnect", "ompl:QRRT"]
settings:
  - {label: default, args: []}
seeds: [1]
