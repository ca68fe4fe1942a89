# The generated families (data/generated/) again, anthroplan alone with the cell-level A* and lazy evaluation
# (--search cells --evaluation lazy: only the cells the search reaches are classified), to set beside the
# generated profile's default (region search, eager): make experiments PROFILE=generated_lazy. About 5 min.
format: anthroplan-sweep/1
name: generated_lazy
time_limit_s: 10
memory_limit_mb: 4000
problems:
  - {generated: data/generated/bomb_aperture-medium}
  - {generated: data/generated/bomb_clutter-medium}
  - {generated: data/generated/bomb_low_beam-medium}
  - {generated: data/generated/bomb_shelves-medium}
  - {generated: data/generated/human_aperture-medium}
  - {generated: data/generated/human_clutter-medium}
  - {generated: data/generated/human_low_beam-medium}
  - {generated: data/generated/human_shelves-medium}
planners: [cgroups]
settings:
  - {label: cells-lazy, args: [--smooth, none, --search, cells, --evaluation, lazy]}
seeds: [1]
