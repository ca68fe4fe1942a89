format: anthroplan-problem/1
figure: ../ok/arm.urdf
srdf: ../ok/arm.srdf
scene: ../ok/empty.scene.yaml
request: request.yaml
