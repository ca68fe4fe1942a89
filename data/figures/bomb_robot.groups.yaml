# The paper's 13-group scheme for the bomb-disposal robot (Ching and Badler, section 3.2): the base point; the
# waist (2 + 1); the right arm: shoulder (2), shoulder and elbow (2), wrist (2 + 1); the left arm likewise;
# the head (1 + 1). In planning order; each group after the first is parameterized by the one before it.
format: anthroplan-groups/1
groups:
  - {branch: base, joints: [base_x, base_y, base_yaw]}
  - {branch: spine, joints: [waist_yaw, waist_pitch]}
  - {branch: spine, joints: [waist_roll]}
  - {branch: right_arm, joints: [r_arm_1, r_arm_2]}
  - {branch: right_arm, joints: [r_arm_3, r_arm_4]}
  - {branch: right_arm, joints: [r_arm_5, r_arm_6]}
  - {branch: right_arm, joints: [r_arm_7]}
  - {branch: left_arm, joints: [l_arm_1, l_arm_2]}
  - {branch: left_arm, joints: [l_arm_3, l_arm_4]}
  - {branch: left_arm, joints: [l_arm_5, l_arm_6]}
  - {branch: left_arm, joints: [l_arm_7]}
  - {branch: head, joints: [head_pan]}
  - {branch: head, joints: [head_tilt]}
