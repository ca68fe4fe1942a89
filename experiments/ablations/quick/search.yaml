# Ablation (search, quick profile): Cspace evaluation and search: region-graph A* (eager, the default), cell A* eager, cell A* lazy.
# Each variant re-plans with its own search alone (--replan-other-search off), so that it stays what it says.
# Three shipped problems, one seed, 10 s per run: a small version of the paper's table for CI
# (make paper). The paper profile is experiments/ablations/paper/search.yaml.
format: anthroplan-sweep/1
name: search-quick
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - data/problems/human_clutter.yaml
  - data/problems/bomb_robot_clutter.yaml
  - data/problems/two_apertures.yaml
planners: [cgroups]
settings:
  - {label: regions-eager, args: [--search, regions, --evaluation, eager, --replan-other-search, "off"]}
  - {label: cells-eager, args: [--search, cells, --evaluation, eager, --replan-other-search, "off"]}
  - {label: cells-lazy, args: [--search, cells, --evaluation, lazy, --replan-other-search, "off"]}
seeds: [1]
