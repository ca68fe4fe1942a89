format: anthroplan-problem/1
name: srdf_other_robot
figure: ../../ok/arm.urdf
srdf: arm.srdf
scene: ../../ok/empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
