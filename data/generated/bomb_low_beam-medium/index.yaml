# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family bomb_low_beam --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: bomb_low_beam
figure: bomb
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {lintel_m: 1.1800, opening_m: 1.3000, obstacles: 2}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: bomb_low_beam-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {wall_x_m: 1.5947, opening_y_m: [-0.9794, 0.3206], lintel_m: 1.1800, obstacles: 2}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: bomb_low_beam-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {wall_x_m: 1.2368, opening_y_m: [-1.1003, 0.1997], lintel_m: 1.1800, obstacles: 2}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: bomb_low_beam-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4944, 0.2472)"
    parameters: {wall_x_m: 1.7673, opening_y_m: [-0.2638, 1.0362], lintel_m: 1.1800, obstacles: 2}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: bomb_low_beam-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851097
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4941, 0.2471)"
    parameters: {wall_x_m: 1.5354, opening_y_m: [-0.9590, 0.3410], lintel_m: 1.1800, obstacles: 2}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: bomb_low_beam-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4943, 0.2414)"
    parameters: {wall_x_m: 1.7315, opening_y_m: [-1.0497, 0.2503], lintel_m: 1.1800, obstacles: 2}
