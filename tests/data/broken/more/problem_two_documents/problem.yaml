format: anthroplan-problem/1
name: ok_arm
figure: ../../ok/arm.urdf
srdf: ../../ok/arm.srdf
scene: ../../ok/empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}

---
goal: {j1: 1.5}
