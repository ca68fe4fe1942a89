# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family human_shelves --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: human_shelves
figure: human
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {arms: 1, gap_m: 0.3000, shelf_distance_m: [0.3500, 0.5000], depth_m: [0.1000, 0.2000], clearance_m: 0.0200, waist: true, start: rest}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: human_shelves-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.7143, 0.0952)"
    parameters: {shelf_front_x_m: 0.4917, shelf_depth_m: 0.3500, shelf_width_m: 0.9961, shelf_centre_y_m: -0.3246, board_tops_m: [0.5795, 0.8995, 1.2195, 1.5395, 1.8595], goal_slot: [0.8995, 1.1995], depth_m: [0.1923]}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: human_shelves-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2333)"
    parameters: {shelf_front_x_m: 0.4550, shelf_depth_m: 0.3500, shelf_width_m: 1.1523, shelf_centre_y_m: -0.7431, board_tops_m: [0.4269, 0.7469, 1.0669, 1.3869, 1.7069], goal_slot: [1.3869, 1.6869], depth_m: [0.1746]}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: human_shelves-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.7273, 0.0909)"
    parameters: {shelf_front_x_m: 0.4949, shelf_depth_m: 0.3500, shelf_width_m: 1.1852, shelf_centre_y_m: -0.7740, board_tops_m: [0.6113, 0.9313, 1.2513, 1.5713, 1.8913], goal_slot: [0.9313, 1.2313], depth_m: [0.1569]}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: human_shelves-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851097
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.8571, 0.0476)"
    parameters: {shelf_front_x_m: 0.4902, shelf_depth_m: 0.3500, shelf_width_m: 1.1823, shelf_centre_y_m: -0.3148, board_tops_m: [0.5093, 0.8293, 1.1493, 1.4693, 1.7893], goal_slot: [1.1493, 1.4493], depth_m: [0.1903]}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: human_shelves-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.7273, 0.0909)"
    parameters: {shelf_front_x_m: 0.4994, shelf_depth_m: 0.3500, shelf_width_m: 1.1237, shelf_centre_y_m: 0.1375, board_tops_m: [0.5480, 0.8680, 1.1880, 1.5080, 1.8280], goal_slot: [0.8680, 1.1680], depth_m: [0.1544]}
