format: anthroplan-problem/1
figure: ../ok/arm.urdf
scene: ../ok/empty.scene.yaml
request: request.yaml
