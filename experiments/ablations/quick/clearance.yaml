# Ablation (clearance, quick profile): the clearance variable, 0 to 4 cells (relaxed one cell at a time when no path exists).
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/clearance.yaml.
format: anthroplan-sweep/1
name: clearance-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: "0", args: [--clearance, 0]}
  - {label: "1", args: [--clearance, 1]}
  - {label: "2", args: [--clearance, 2]}
  - {label: "3", args: [--clearance, 3]}
  - {label: "4", args: [--clearance, 4]}
seeds: [1]
