# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family bomb_clutter --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: bomb_clutter
figure: bomb
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {obstacles: 9, blockers: 1, margin_m: 0.2500}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: bomb_clutter-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {corridor_m: [[-0.9369, -0.4888], [0.4196, 1.1390], [2.5018, 1.1390], [3.6365, -0.5000]], corridor_half_width_m: 1.2269, obstacles: 10}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: bomb_clutter-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4948, 0.2474)"
    parameters: {corridor_m: [[-1.1754, 0.2859], [0.1812, -1.2245], [2.6100, -1.2245], [3.6541, 0.2525]], corridor_half_width_m: 1.1656, obstacles: 10}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: bomb_clutter-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4945, 0.2418)"
    parameters: {corridor_m: [[-0.8218, -0.8637], [0.7343, 1.0069], [2.5014, 1.0069], [3.6848, -0.8002]], corridor_half_width_m: 1.2159, obstacles: 10}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: bomb_clutter-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851097
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4945, 0.2418)"
    parameters: {corridor_m: [[-0.9764, -0.9512], [0.1652, 1.1968], [2.1914, 1.1968], [3.5252, -0.7464]], corridor_half_width_m: 1.1650, obstacles: 10}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: bomb_clutter-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2444)"
    parameters: {corridor_m: [[-0.8457, -0.8433], [0.1339, 1.2044], [2.5508, 1.2044], [3.6357, -0.7092]], corridor_half_width_m: 1.1755, obstacles: 10}
