# The problems of one generate_problems.py run. Regenerate with (from the repository root):
#   experiments/generate_problems.py --family human_aperture --difficulty medium --count 5 --seed 1 -o DIR
format: anthroplan-generated/1
generator: experiments/generate_problems.py
generator_version: 1
family: human_aperture
figure: human
difficulty: medium
seed: 1
count: 5
difficulty_parameters: {arms: 2, gap_m: 0.3300, wall_distance_m: [0.3800, 0.4800], depth_m: [0.1200, 0.2400], clearance_m: 0.0200}
checks: anthroplan check (start and goal valid); straight start-goal line blocked (samples at <= 0.05 rad/m through anthroplan check)
problems:
  - file: 0000.yaml
    scene: 0000.scene.yaml
    name: human_aperture-medium-0000
    first_sub_seed: 288545019
    sub_seed: 288545019
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2368)"
    parameters: {wall_near_face_x_m: 0.4458, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.4682, -0.1171, 1.4060, 1.7360], [0.1603, 0.5560, 1.4723, 1.8023]], depth_m: [0.2037, 0.1530]}
  - file: 0001.yaml
    scene: 0001.scene.yaml
    name: human_aperture-medium-0001
    first_sub_seed: 1222356006
    sub_seed: 1222356006
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4865, 0.2432)"
    parameters: {wall_near_face_x_m: 0.3861, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.4807, -0.0952, 1.3031, 1.6331], [0.0302, 0.4068, 1.4531, 1.7831]], depth_m: [0.2165, 0.2026]}
  - file: 0002.yaml
    scene: 0002.scene.yaml
    name: human_aperture-medium-0002
    first_sub_seed: 1819850096
    sub_seed: 1819850096
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.5000, 0.2500)"
    parameters: {wall_near_face_x_m: 0.4745, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.4366, -0.0439, 1.3427, 1.6727], [0.0754, 0.4566, 1.1827, 1.5127]], depth_m: [0.1626, 0.1718]}
  - file: 0003.yaml
    scene: 0003.scene.yaml
    name: human_aperture-medium-0003
    first_sub_seed: 1722851097
    sub_seed: 1722851097
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4848, 0.2424)"
    parameters: {wall_near_face_x_m: 0.4359, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.2730, 0.1191, 1.1034, 1.4334], [0.1947, 0.5365, 1.3780, 1.7080]], depth_m: [0.2188, 0.2112]}
  - file: 0004.yaml
    scene: 0004.scene.yaml
    name: human_aperture-medium-0004
    first_sub_seed: 1640193507
    sub_seed: 1640193507
    rejected: {screened: 0, invalid: 0, trivial: 0}
    straight_line: "blocked (an invalid sample among t = 0.4839, 0.2258)"
    parameters: {wall_near_face_x_m: 0.4686, wall_thickness_m: 0.1000, windows_y0_y1_z0_z1_m: [[-0.5247, -0.1455, 1.1848, 1.5148], [0.0199, 0.3782, 1.2856, 1.6156]], depth_m: [0.1806, 0.1882]}
