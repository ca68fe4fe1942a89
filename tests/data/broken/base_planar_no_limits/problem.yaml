format: anthroplan-problem/1
figure: ../ok/arm.urdf
scene: ../ok/empty.scene.yaml
base:
  type: planar
  origin: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
start: {j1: 0.1}
goal: {j1: 1.0}
