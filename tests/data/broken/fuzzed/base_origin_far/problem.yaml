format: anthroplan-problem/1
figure: ../../ok/arm.urdf
base:
  type: fixed
  origin: {xyz: [1e308, 0, 0]}
scene: ../../ok/empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
