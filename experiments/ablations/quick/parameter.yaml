# Ablation (parameter, quick profile): the parameter of each group: nontemporal (the preceding group may back up; default) or temporal.
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/parameter.yaml.
format: anthroplan-sweep/1
name: parameter-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: nontemporal, args: [--parameter, nontemporal]}
  - {label: temporal, args: [--parameter, temporal]}
seeds: [1]
