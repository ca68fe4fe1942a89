# Ablation (resolution, quick profile): grid resolution: cells per axis of every group grid.
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/resolution.yaml.
format: anthroplan-sweep/1
name: resolution-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: "16", args: [--resolution, 16]}
  - {label: "24", args: [--resolution, 24]}
  - {label: "32", args: [--resolution, 32]}
  - {label: "48", args: [--resolution, 48]}
seeds: [1]
