format: anthroplan-groups/1
groups:
  - {branch: arm, joints: [j1]}
  - {branch: arm, joints: [j2, j1]}
