# The 48-DOF human of ../external/human-gazebo before the wall with two apertures: from arms at its sides to
# both arms reaching forward through the apertures (the paper's Figure 7 with a 48-DOF figure).
format: anthroplan-problem/1
name: human48_two_apertures
figure: ../external/human-gazebo/humanSubject01_48dof.urdf
base:
  type: planar_z
  origin: {xyz: [0, 0, 0.935], rpy: [0, 0, 0]}   # soles 1 cm above the floor
  limits: {base_x: [-0.5, 0.2], base_y: [-0.5, 0.5], base_z: [-0.2, 0.05]}
scene: ../scenes/two_apertures.scene.yaml
start: {jRightShoulder_rotx: 1.2, jLeftShoulder_rotx: -1.2}
goal: {jRightShoulder_rotz: 1.4, jLeftShoulder_rotz: -1.4}
