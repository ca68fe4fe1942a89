format: anthroplan-problem/1
figure: ../../ok/arm.urdf
base:
  type: planar
  limits: {base_x: [-1, 1], base_y: [-1, 1], base_x: [-5, 5]}
scene: ../../ok/empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
