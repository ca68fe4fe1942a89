format: anthroplan-problem/1
name: ok_arm_request
figure: arm.urdf
srdf: arm.srdf
scene: empty.scene.yaml
request: request.yaml
