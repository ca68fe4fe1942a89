# Ablation (smoothing, quick profile): post-processing: none, shortcuts, shortcuts + NLopt (the default), OMPL's
# PathSimplifier, and PathSimplifier required to keep each link as far as NLopt keeps it at the least (the
# comparison at equal clearance).
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/smoothing.yaml.
format: anthroplan-sweep/1
name: smoothing-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: none, args: [--smooth, none]}
  - {label: shortcut, args: [--smooth, shortcut]}
  - {label: nlopt, args: [--smooth, nlopt]}
  - {label: ompl, args: [--smooth, ompl]}
  - {label: ompl-safety, args: [--smooth, ompl-safety]}
seeds: [1]
