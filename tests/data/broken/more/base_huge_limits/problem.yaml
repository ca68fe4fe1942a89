format: anthroplan-problem/1
figure: ../../ok/arm.urdf
scene: ../../ok/empty.scene.yaml
base:
  type: planar
  limits: {base_x: [-1e308, 1e308], base_y: [-1, 1]}
start: {j1: 0.1}
goal: {j1: 1.0}
