# bomb_robot_clutter with the paper's own 13-group scheme (data/figures/bomb_robot.groups.yaml).
format: anthroplan-problem/1
name: bomb_robot_clutter_paper_groups
figure: ../figures/bomb_robot.urdf
srdf: ../figures/bomb_robot.srdf
base:
  type: planar
  origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  limits: {base_x: [-1.5, 4.5], base_y: [-1.6, 1.6]}
scene: ../scenes/bomb_robot_clutter.scene.yaml
groups: ../figures/bomb_robot.groups.yaml
start: {base_x: -1.0, base_y: 0.2}
goal: {base_x: 3.6, base_y: -0.6, base_yaw: 0.0, r_arm_2: 0.3, l_arm_2: 0.3}
