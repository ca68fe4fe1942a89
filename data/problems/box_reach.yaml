# A two-handed reach into an open crate in front of the human: from rest to both hands inside, past the
# crate's low near wall.
format: anthroplan-problem/1
name: box_reach
figure: ../figures/human.urdf
srdf: ../figures/human.srdf
base:
  type: planar_z
  origin: {xyz: [0, 0, 0.9275], rpy: [0, 0, 0]}
  limits: {base_x: [-0.4, 0.2], base_y: [-0.3, 0.3], base_z: [-0.2, 0.02]}
scene: ../scenes/box_reach.scene.yaml
start: {}
goal: {r_shoulder_flex: 0.6, l_shoulder_flex: 0.6, r_elbow_flex: 0.9, l_elbow_flex: 0.9, r_shoulder_abduct: -0.05, l_shoulder_abduct: -0.05, r_wrist_flex: 0.5, l_wrist_flex: 0.5}
