# The human standing in the simple room before the table, from rest to the right hand reaching over the table.
format: anthroplan-problem/1
name: human_simple
figure: ../figures/human.urdf
srdf: ../figures/human.srdf
base:
  type: planar_z
  origin: {xyz: [0, 0, 0.9275], rpy: [0, 0, 0]}   # pelvis (hip-joint centre) height: soles at z = 0
  limits: {base_x: [-1.0, 3.0], base_y: [-1.5, 1.5], base_z: [-0.4, 0.05]}
scene: ../scenes/simple_room.scene.yaml
start: {}
goal: {r_shoulder_flex: 1.3, r_elbow_flex: 0.6, l_shoulder_flex: 0.4, waist_flex: 0.15}
