# The human in a cluttered corner: from rest to both forearms raised towards the shelf in front (collision
# tests, benchmarks).
format: anthroplan-problem/1
name: human_clutter
figure: ../figures/human.urdf
srdf: ../figures/human.srdf
base:
  type: planar_z
  origin: {xyz: [0, 0, 0.9275], rpy: [0, 0, 0]}
  limits: {base_x: [-0.3, 0.3], base_y: [-0.3, 0.3], base_z: [-0.3, 0.05]}
scene: ../scenes/cluttered_room.scene.yaml
start: {}
goal: {r_shoulder_flex: 0.9, l_shoulder_flex: 0.9, r_elbow_flex: 0.9, l_elbow_flex: 0.9}
