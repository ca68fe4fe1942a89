format: anthroplan-problem/1
figure: ../../ok/arm.urdf
srdf: ../../ok/arm.srdf
scene: ../../ok/empty.scene.yaml
groups: arm.groups.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
