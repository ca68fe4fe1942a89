# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family bomb_shelves --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: bomb_shelves
figure: bomb
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {arms: 1, gap_m: 0.3000, shelf_distance_m: [0.5800, 0.6800], depth_m: [0.1000, 0.2000], clearance_m: 0.0200, back_m: [0.6000, 1.0000], yaw: 0.3000, waist: true, start: stowed}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: bomb_shelves-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545021
    rejected: {screened: 0, invalid: 0, trivial: 2}
    straight_line: "blocked (an invalid sample among t = 0.3548, 0.6129)"
    parameters: {shelf_front_x_m: 0.5972, shelf_depth_m: 0.3500, shelf_width_m: 1.1302, shelf_centre_y_m: -0.4606, board_tops_m: [0.3430, 0.6630, 0.9830, 1.3030], goal_slot: [0.3430, 0.6430], depth_m: [0.1716]}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: bomb_shelves-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4865, 0.2432)"
    parameters: {shelf_front_x_m: 0.6088, shelf_depth_m: 0.3500, shelf_width_m: 0.9737, shelf_centre_y_m: -0.2951, board_tops_m: [0.2599, 0.5799, 0.8999, 1.2199, 1.5399], goal_slot: [0.2599, 0.5599], depth_m: [0.1362]}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: bomb_shelves-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850098
    rejected: {screened: 0, invalid: 2, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {shelf_front_x_m: 0.6640, shelf_depth_m: 0.3500, shelf_width_m: 0.9442, shelf_centre_y_m: 0.0237, board_tops_m: [0.2696, 0.5896, 0.9096, 1.2296, 1.5496], goal_slot: [0.5896, 0.8896], depth_m: [0.1112]}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: bomb_shelves-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851098
    rejected: {screened: 0, invalid: 0, trivial: 1}
    straight_line: "blocked (an invalid sample among t = 0.4815, 0.2222)"
    parameters: {shelf_front_x_m: 0.6468, shelf_depth_m: 0.3500, shelf_width_m: 0.9682, shelf_centre_y_m: -0.2209, board_tops_m: [0.5641, 0.8841, 1.2041, 1.5241], goal_slot: [0.5641, 0.8641], depth_m: [0.1012]}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: bomb_shelves-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193515
    rejected: {screened: 1, invalid: 3, trivial: 4}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {shelf_front_x_m: 0.6045, shelf_depth_m: 0.3500, shelf_width_m: 1.1132, shelf_centre_y_m: -0.0343, board_tops_m: [0.4100, 0.7300, 1.0500, 1.3700], goal_slot: [0.4100, 0.7100], depth_m: [0.1789]}
