# Ablation (grouping, quick profile): grouping size: 1, 2 or 3 joints per Cspace group (the headline ablation).
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/grouping.yaml.
format: anthroplan-sweep/1
name: grouping-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: "1", args: [--joints-per-group, 1]}
  - {label: "2", args: [--joints-per-group, 2]}
  - {label: "3", args: [--joints-per-group, 3]}
seeds: [1]
