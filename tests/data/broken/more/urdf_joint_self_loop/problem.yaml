format: anthroplan-problem/1
name: urdf_joint_self_loop
figure: arm.urdf
srdf: ../../ok/arm.srdf
scene: ../../ok/empty.scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
