# The bomb-disposal robot in the simple room: from beside the back wall to the far end, arms reaching forward.
format: anthroplan-problem/1
name: bomb_robot_simple
figure: ../figures/bomb_robot.urdf
srdf: ../figures/bomb_robot.srdf
base:
  type: planar
  origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}        # track bottoms at z = 0
  limits: {base_x: [-1.0, 4.0], base_y: [-1.5, 1.5]}
scene: ../scenes/simple_room.scene.yaml
start: {base_x: -0.6, base_y: -1.2}
goal: {base_x: 3.6, base_y: -1.1, base_yaw: 0.3, r_arm_2: 0.3, l_arm_2: 0.3}
