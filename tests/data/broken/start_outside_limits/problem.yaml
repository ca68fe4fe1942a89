format: anthroplan-problem/1
figure: ../ok/arm.urdf
scene: ../ok/empty.scene.yaml
start: {j1: 2.5}
goal: {j1: 1.0}
