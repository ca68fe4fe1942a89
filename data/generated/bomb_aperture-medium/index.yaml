# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family bomb_aperture --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: bomb_aperture
figure: bomb
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {arms: 2, gap_m: 0.3200, wall_distance_m: [0.5800, 0.6800], depth_m: [0.1000, 0.2200], clearance_m: 0.0200, back_m: [0.6000, 1.0000], yaw: 0.3000, start: stowed, waist: false}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: bomb_aperture-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.8750, 0.0625)"
    parameters: {wall_near_face_x_m: 0.5871, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.4933, -0.1424, 0.5605, 0.8805], [0.2069, 0.5799, 0.6131, 0.9331]], depth_m: [0.1870, 0.2097]}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: bomb_aperture-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4872, 0.2308)"
    parameters: {wall_near_face_x_m: 0.6765, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.6795, -0.3030, 0.5781, 0.8981], [-0.0560, 0.2866, 0.7203, 1.0403]], depth_m: [0.1516, 0.1649]}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: bomb_aperture-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4878, 0.2439)"
    parameters: {wall_near_face_x_m: 0.6604, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.5883, -0.2429, 0.6369, 0.9569], [0.1913, 0.5381, 0.7826, 1.1026]], depth_m: [0.2004, 0.1574]}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: bomb_aperture-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851099
    rejected: {screened: 0, invalid: 2, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.3429, 0.6000)"
    parameters: {wall_near_face_x_m: 0.5896, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.5348, -0.2069, 0.4266, 0.7466], [0.3429, 0.7123, 0.5063, 0.8263]], depth_m: [0.1100, 0.2050]}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: bomb_aperture-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {wall_near_face_x_m: 0.6341, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.3403, -0.0012, 0.4993, 0.8193], [0.1789, 0.5464, 0.4332, 0.7532]], depth_m: [0.1510, 0.1663]}
