format: anthroplan-problem/1
name: scene_obj_bad_face
figure: ../ok/arm.urdf
srdf: ../ok/arm.srdf
scene: scene.yaml
start: {j1: 0.1}
goal: {j1: 1.0}
