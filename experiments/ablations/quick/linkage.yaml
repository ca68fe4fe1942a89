# Ablation (linkage, quick profile): what the first (base) group checks: the paper's Figure 3 options.
# Four shipped problems (three_doorways among them: the three linkages of Figure 3 take different doorways
# there), one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/linkage.yaml.
format: anthroplan-sweep/1
name: linkage-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
  - data/problems/three_doorways.yaml
planners: [cgroups]
settings:
  - {label: own_links, args: [--first-group-linkage, own_links]}
  - {label: full_torso, args: [--first-group-linkage, full_torso]}
  - {label: upright_thickness, args: [--first-group-linkage, upright_thickness]}
  - {label: minimum_dimension, args: [--first-group-linkage, minimum_dimension]}
seeds: [1]
