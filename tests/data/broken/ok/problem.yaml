format: anthroplan-problem/1
name: ok_arm
figure: arm.urdf
srdf: arm.srdf
scene: empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
