# The bomb-disposal robot crosses a dividing wall with three doorways of different shapes
# (scenes/three_doorways.scene.yaml): which one its base path takes depends on the first-group linkage
# (--first-group-linkage, the paper's Figure 3). Start and goal straight across, arms and torso unchanged.
format: anthroplan-problem/1
name: three_doorways
figure: ../figures/bomb_robot.urdf
srdf: ../figures/bomb_robot.srdf
base:
  type: planar
  origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  limits: {base_x: [-0.5, 4.5], base_y: [-2.4, 2.4]}
scene: ../scenes/three_doorways.scene.yaml
start: {base_x: 0.0, base_y: 0.0}
goal: {base_x: 4.0, base_y: 0.0}
