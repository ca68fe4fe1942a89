# The paper's Figure 7: the human standing before a wall with two apertures, from arms at rest to both arms
# reaching through them.
format: anthroplan-problem/1
name: two_apertures
figure: ../figures/human.urdf
srdf: ../figures/human.srdf
base:
  type: planar_z
  origin: {xyz: [0, 0, 0.9275], rpy: [0, 0, 0]}
  limits: {base_x: [-0.5, 0.2], base_y: [-0.5, 0.5], base_z: [-0.3, 0.02]}
scene: ../scenes/two_apertures.scene.yaml
start: {}
goal: {r_shoulder_flex: 1.55, l_shoulder_flex: 1.55, r_shoulder_abduct: 0.0, l_shoulder_abduct: 0.0}
