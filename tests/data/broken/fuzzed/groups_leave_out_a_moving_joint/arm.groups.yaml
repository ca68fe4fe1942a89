format: anthroplan-groups/1
groups:
  - {branch: arm, joints: [j2]}
