# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family human_clutter --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: human_clutter
figure: human
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {obstacles: 12, blockers: 1, distance_m: [0.3500, 0.8000], size_m: [0.0600, 0.2000], clearance_m: 0.0500, waist: true, start: rest}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: human_clutter-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {obstacles: 13, blockers: 1, cover_clearance_m: 0.0658}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: human_clutter-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {obstacles: 13, blockers: 1, cover_clearance_m: 0.0594}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: human_clutter-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.7500, 0.1154)"
    parameters: {obstacles: 13, blockers: 1, cover_clearance_m: 0.0882}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: human_clutter-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851098
    rejected: {screened: 0, invalid: 1, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {obstacles: 13, blockers: 1, cover_clearance_m: 0.0665}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: human_clutter-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.3556, 0.6000)"
    parameters: {obstacles: 13, blockers: 1, cover_clearance_m: 0.0668}
