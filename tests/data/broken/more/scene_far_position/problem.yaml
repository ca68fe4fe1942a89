format: anthroplan-problem/1
name: scene_far_position
figure: ../../ok/arm.urdf
srdf: ../../ok/arm.srdf
scene: scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
