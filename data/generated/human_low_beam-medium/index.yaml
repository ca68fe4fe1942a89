# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family human_low_beam --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: human_low_beam
figure: human
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {modes: [over, under], beam_distance_m: [0.3800, 0.5000], section_m: 0.0800, depth_m: [0.1000, 0.2000], clearance_m: 0.0300}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: human_low_beam-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.7297, 0.1081)"
    parameters: {beam_x_m: 0.4589, beam_z_m: 1.3894, section_m: 0.0800, shape: pipe, modes: {right: under, left: over}, depth_m: [0.1681, 0.1587]}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: human_low_beam-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.3750, 0.6250)"
    parameters: {beam_x_m: 0.3874, beam_z_m: 1.3018, section_m: 0.0800, shape: box, modes: {right: over, left: under}, depth_m: [0.1592, 0.1723]}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: human_low_beam-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.8649, 0.0541)"
    parameters: {beam_x_m: 0.4935, beam_z_m: 1.4107, section_m: 0.0800, shape: pipe, modes: {right: over, left: under}, depth_m: [0.1644, 0.1872]}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: human_low_beam-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851097
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.3659, 0.6098)"
    parameters: {beam_x_m: 0.4471, beam_z_m: 1.2952, section_m: 0.0800, shape: box, modes: {right: over, left: under}, depth_m: [0.1609, 0.1667]}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: human_low_beam-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.8718, 0.0513)"
    parameters: {beam_x_m: 0.4863, beam_z_m: 1.4732, section_m: 0.0800, shape: box, modes: {right: over, left: under}, depth_m: [0.1303, 0.1951]}
