format: anthroplan-problem/1
figure: arm.urdf
scene: ../../ok/empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
