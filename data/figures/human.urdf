<?xml version="1.0"?>
<!--
  anthroplan: "human" - a Jack-like 31-DOF human figure (50th-percentile adult male), for
  Ching & Badler, "Fast Motion Planning for Anthropometric Figures with Many Degrees of Freedom".

  SOURCE OF DIMENSIONS: segment lengths as fractions of stature H from Drillis, Contini & Bluestein
  (1964), "Body segment parameters", Artificial Limbs 8(1):44-66, as reproduced in D. A. Winter,
  "Biomechanics and Motor Control of Human Movement" (4th ed., 2009), Fig. 4.1; H = 1.75 m.
    hip joint height 0.530H = 0.9275 m (= pelvis origin above the floor; soles at z = 0)
    knee 0.285H = 0.49875 m -> thigh 0.42875 m;  ankle 0.039H = 0.06825 m -> shank 0.4305 m
    shoulder height 0.818H = 1.4315 m; upper arm 0.186H = 0.3255 m; forearm 0.146H = 0.2555 m;
    hand 0.108H = 0.189 m; foot length 0.152H = 0.266 m, foot breadth 0.055H = 0.096 m;
    head (vertex-chin) 0.130H = 0.2275 m (top of head sphere at 1.75 m); chest breadth 0.174H = 0.305 m;
    hip breadth 0.191H = 0.334 m; shoulder breadth 0.259H = 0.453 m.
  Segment masses: Dempster (1955) fractions of body mass M = 75 kg, as in Winter Table 4.1
    (hand 0.006, forearm 0.016, upper arm 0.028, thigh 0.100, leg 0.0465, foot 0.0145,
    head+neck 0.081, thorax+abdomen 0.355, pelvis 0.142); inertias are those of the collision primitives.
  ESTIMATES (not in the tables): lumbar (waist) joint 0.10 m above the hip centre; neck joint at
    0.840H = 1.47 m; shoulder joint centres +-0.205 m and hip joint centres +-0.080 m from the midline;
    segment depths and limb radii. The collision torso (0.28 m wide) and pelvis (0.30 m) are narrower
    than the body breadths above so that, standing with the arms hanging, the arms clear the trunk
    by >= 1.5 cm (a collision model cannot let the arms touch the body at the zero pose).
  JOINT LIMITS: rounded typical adult active ranges of motion (of the kind tabulated by the AAOS and in
    NASA-STD-3000 Vol. I, ch. 3 "Anthropometry and Biomechanics"); not copied verbatim from one table.
  Conventions: metres, radians, URDF rpy; x forward, y left, z up; root link "pelvis" at the hip-joint
    centre (no joint to the world: the planner adds a planar_z base in front of it).
  Positive joint angles: flexion (forward / toes-up for the ankle), abduction, internal (medial)
    rotation, pronation, wrist flexion (towards the palm), ulnar deviation, inversion; waist_lateral
    positive bends to the right, twists positive counter-clockwise seen from above.
  All joints 0: standing upright, arms hanging at the sides with the palms facing the thighs.
  Joint order (depth-first, document order): waist, right arm, left arm, neck/head, right leg, left leg.
-->
<robot name="human">
  <material name="skin"><color rgba="0.85 0.70 0.55 1"/></material>
  <link name="pelvis">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="10.65"/>
      <inertia ixx="0.105524" ixy="0" ixz="0" iyy="0.0611488" iyz="0" izz="0.115375"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><box size="0.2 0.3 0.17"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><box size="0.2 0.3 0.17"/></geometry></collision>
  </link>

  <!-- waist: pelvis -> lumbar1 -> lumbar2 -> torso (lumbar joint 0.10 m above the hip centre) -->
  <joint name="waist_flex" type="revolute">
    <parent link="pelvis"/><child link="lumbar1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="1.308997" effort="100" velocity="2"/>
  </joint>
  <link name="lumbar1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="waist_lateral" type="revolute">
    <parent link="lumbar1"/><child link="lumbar2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.610865" upper="0.610865" effort="100" velocity="2"/>
  </joint>
  <link name="lumbar2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="waist_twist" type="revolute">
    <parent link="lumbar2"/><child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="100" velocity="2"/>
  </joint>
  <link name="torso">
    <inertial><origin xyz="0 0 0.225" rpy="0 0 0"/><mass value="26.625"/>
      <inertia ixx="0.584197" ixy="0" ixz="0" iyy="0.527619" iyz="0" izz="0.291322"/></inertial>
    <visual><origin xyz="0 0 0.225" rpy="0 0 0"/><geometry><box size="0.23 0.28 0.43"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 0.225" rpy="0 0 0"/><geometry><box size="0.23 0.28 0.43"/></geometry></collision>
  </link>

  <!-- right arm: clavicle (fixed to the torso), shoulder 3, elbow 1, wrist 3 -->
  <joint name="r_clavicle_joint" type="fixed">
    <parent link="torso"/><child link="r_clavicle"/>
    <origin xyz="0 -0.02 0.404" rpy="0 0 0"/>
  </joint>
  <link name="r_clavicle">
    <inertial><origin xyz="0 -0.0875 0" rpy="1.570796 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0006925" ixy="0" ixz="0" iyy="0.0006925" iyz="0" izz="0.00018375"/></inertial>
    <visual><origin xyz="0 -0.0875 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.155"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 -0.0875 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.155"/></geometry></collision>
  </link>
  <joint name="r_shoulder_flex" type="revolute">
    <parent link="r_clavicle"/><child link="r_shoulder_link1"/>
    <origin xyz="0 -0.185 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="3.054326" effort="100" velocity="2"/>
  </joint>
  <link name="r_shoulder_link1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_shoulder_abduct" type="revolute">
    <parent link="r_shoulder_link1"/><child link="r_shoulder_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.523599" upper="2.879793" effort="100" velocity="2"/>
  </joint>
  <link name="r_shoulder_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_shoulder_twist" type="revolute">
    <parent link="r_shoulder_link2"/><child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.22173" effort="100" velocity="2"/>
  </joint>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.16275" rpy="0 0 0"/><mass value="2.1"/>
      <inertia ixx="0.0196044" ixy="0" ixz="0" iyy="0.0196044" iyz="0" izz="0.00212625"/></inertial>
    <visual><origin xyz="0 0 -0.16275" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.3255"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.16275" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.3255"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <origin xyz="0 0 -0.3255" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.530727" effort="100" velocity="2"/>
  </joint>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.12775" rpy="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.00689552" ixy="0" ixz="0" iyy="0.00689552" iyz="0" izz="0.000735"/></inertial>
    <visual><origin xyz="0 0 -0.12775" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.2555"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.12775" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.2555"/></geometry></collision>
  </link>
  <joint name="r_wrist_twist" type="revolute">
    <parent link="r_forearm"/><child link="r_wrist_link1"/>
    <origin xyz="0 0 -0.2555" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.48353" upper="1.396263" effort="100" velocity="2"/>
  </joint>
  <link name="r_wrist_link1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_wrist_flex" type="revolute">
    <parent link="r_wrist_link1"/><child link="r_wrist_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.22173" upper="1.396263" effort="100" velocity="2"/>
  </joint>
  <link name="r_wrist_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_wrist_deviation" type="revolute">
    <parent link="r_wrist_link2"/><child link="r_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.523599" effort="100" velocity="2"/>
  </joint>
  <link name="r_hand">
    <inertial><origin xyz="0 0 -0.0945" rpy="0 0 0"/><mass value="0.45"/>
      <inertia ixx="0.00137329" ixy="0" ixz="0" iyy="0.00164329" iyz="0" izz="0.0003375"/></inertial>
    <visual><origin xyz="0 0 -0.0945" rpy="0 0 0"/><geometry><box size="0.09 0.03 0.189"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.0945" rpy="0 0 0"/><geometry><box size="0.09 0.03 0.189"/></geometry></collision>
  </link>

  <!-- left arm: clavicle (fixed to the torso), shoulder 3, elbow 1, wrist 3 -->
  <joint name="l_clavicle_joint" type="fixed">
    <parent link="torso"/><child link="l_clavicle"/>
    <origin xyz="0 0.02 0.404" rpy="0 0 0"/>
  </joint>
  <link name="l_clavicle">
    <inertial><origin xyz="0 0.0875 0" rpy="1.570796 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0006925" ixy="0" ixz="0" iyy="0.0006925" iyz="0" izz="0.00018375"/></inertial>
    <visual><origin xyz="0 0.0875 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.155"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0.0875 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.035" length="0.155"/></geometry></collision>
  </link>
  <joint name="l_shoulder_flex" type="revolute">
    <parent link="l_clavicle"/><child link="l_shoulder_link1"/>
    <origin xyz="0 0.185 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.047198" upper="3.054326" effort="100" velocity="2"/>
  </joint>
  <link name="l_shoulder_link1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_shoulder_abduct" type="revolute">
    <parent link="l_shoulder_link1"/><child link="l_shoulder_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="2.879793" effort="100" velocity="2"/>
  </joint>
  <link name="l_shoulder_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_shoulder_twist" type="revolute">
    <parent link="l_shoulder_link2"/><child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.570796" upper="1.22173" effort="100" velocity="2"/>
  </joint>
  <link name="l_upper_arm">
    <inertial><origin xyz="0 0 -0.16275" rpy="0 0 0"/><mass value="2.1"/>
      <inertia ixx="0.0196044" ixy="0" ixz="0" iyy="0.0196044" iyz="0" izz="0.00212625"/></inertial>
    <visual><origin xyz="0 0 -0.16275" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.3255"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.16275" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.3255"/></geometry></collision>
  </link>
  <joint name="l_elbow_flex" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <origin xyz="0 0 -0.3255" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.530727" effort="100" velocity="2"/>
  </joint>
  <link name="l_forearm">
    <inertial><origin xyz="0 0 -0.12775" rpy="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.00689552" ixy="0" ixz="0" iyy="0.00689552" iyz="0" izz="0.000735"/></inertial>
    <visual><origin xyz="0 0 -0.12775" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.2555"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.12775" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.2555"/></geometry></collision>
  </link>
  <joint name="l_wrist_twist" type="revolute">
    <parent link="l_forearm"/><child link="l_wrist_link1"/>
    <origin xyz="0 0 -0.2555" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.48353" upper="1.396263" effort="100" velocity="2"/>
  </joint>
  <link name="l_wrist_link1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_wrist_flex" type="revolute">
    <parent link="l_wrist_link1"/><child link="l_wrist_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.22173" upper="1.396263" effort="100" velocity="2"/>
  </joint>
  <link name="l_wrist_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_wrist_deviation" type="revolute">
    <parent link="l_wrist_link2"/><child link="l_hand"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.523599" effort="100" velocity="2"/>
  </joint>
  <link name="l_hand">
    <inertial><origin xyz="0 0 -0.0945" rpy="0 0 0"/><mass value="0.45"/>
      <inertia ixx="0.00137329" ixy="0" ixz="0" iyy="0.00164329" iyz="0" izz="0.0003375"/></inertial>
    <visual><origin xyz="0 0 -0.0945" rpy="0 0 0"/><geometry><box size="0.09 0.03 0.189"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.0945" rpy="0 0 0"/><geometry><box size="0.09 0.03 0.189"/></geometry></collision>
  </link>

  <!-- neck and head -->
  <joint name="neck_flex" type="revolute">
    <parent link="torso"/><child link="neck"/>
    <origin xyz="0 0 0.4425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.047198" upper="0.872665" effort="100" velocity="2"/>
  </joint>
  <link name="neck">
    <inertial><origin xyz="0 0 0.045" rpy="0 0 0"/><mass value="0.825"/>
      <inertia ixx="0.00118078" ixy="0" ixz="0" iyy="0.00118078" iyz="0" izz="0.00124781"/></inertial>
    <visual><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.09"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.09"/></geometry></collision>
  </link>
  <joint name="neck_twist" type="revolute">
    <parent link="neck"/><child link="head"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.22173" upper="1.22173" effort="100" velocity="2"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0.01 0 0.09" rpy="0 0 0"/><mass value="5.25"/>
      <inertia ixx="0.021" ixy="0" ixz="0" iyy="0.021" iyz="0" izz="0.021"/></inertial>
    <visual><origin xyz="0.01 0 0.09" rpy="0 0 0"/><geometry><sphere radius="0.1"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0.01 0 0.09" rpy="0 0 0"/><geometry><sphere radius="0.1"/></geometry></collision>
  </link>

  <!-- right leg: hip 3, knee 1, ankle 2 -->
  <joint name="r_hip_flex" type="revolute">
    <parent link="pelvis"/><child link="r_hip_link1"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523599" upper="2.094395" effort="100" velocity="2"/>
  </joint>
  <link name="r_hip_link1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_hip_abduct" type="revolute">
    <parent link="r_hip_link1"/><child link="r_hip_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.523599" upper="0.785398" effort="100" velocity="2"/>
  </joint>
  <link name="r_hip_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_hip_twist" type="revolute">
    <parent link="r_hip_link2"/><child link="r_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.698132" effort="100" velocity="2"/>
  </joint>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.214375" rpy="0 0 0"/><mass value="7.5"/>
      <inertia ixx="0.124079" ixy="0" ixz="0" iyy="0.124079" iyz="0" izz="0.018375"/></inertial>
    <visual><origin xyz="0 0 -0.214375" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.42875"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.214375" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.42875"/></geometry></collision>
  </link>
  <joint name="r_knee_flex" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/>
    <origin xyz="0 0 -0.42875" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.356194" effort="100" velocity="2"/>
  </joint>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.21525" rpy="0 0 0"/><mass value="3.4875"/>
      <inertia ixx="0.0560413" ixy="0" ixz="0" iyy="0.0560413" iyz="0" izz="0.00435938"/></inertial>
    <visual><origin xyz="0 0 -0.21525" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.4305"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.21525" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.4305"/></geometry></collision>
  </link>
  <joint name="r_ankle_flex" type="revolute">
    <parent link="r_shank"/><child link="r_ankle_link"/>
    <origin xyz="0 0 -0.4305" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.872665" upper="0.349066" effort="100" velocity="2"/>
  </joint>
  <link name="r_ankle_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_ankle_inversion" type="revolute">
    <parent link="r_ankle_link"/><child link="r_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" effort="100" velocity="2"/>
  </joint>
  <link name="r_foot">
    <inertial><origin xyz="0.083 0 -0.034125" rpy="0 0 0"/><mass value="1.0875"/>
      <inertia ixx="0.00126169" ixy="0" ixz="0" iyy="0.0068344" iyz="0" izz="0.00725182"/></inertial>
    <visual><origin xyz="0.083 0 -0.034125" rpy="0 0 0"/><geometry><box size="0.266 0.09625 0.06825"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0.083 0 -0.034125" rpy="0 0 0"/><geometry><box size="0.266 0.09625 0.06825"/></geometry></collision>
  </link>

  <!-- left leg: hip 3, knee 1, ankle 2 -->
  <joint name="l_hip_flex" type="revolute">
    <parent link="pelvis"/><child link="l_hip_link1"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.523599" upper="2.094395" effort="100" velocity="2"/>
  </joint>
  <link name="l_hip_link1">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_hip_abduct" type="revolute">
    <parent link="l_hip_link1"/><child link="l_hip_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.523599" upper="0.785398" effort="100" velocity="2"/>
  </joint>
  <link name="l_hip_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_hip_twist" type="revolute">
    <parent link="l_hip_link2"/><child link="l_thigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.785398" upper="0.698132" effort="100" velocity="2"/>
  </joint>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.214375" rpy="0 0 0"/><mass value="7.5"/>
      <inertia ixx="0.124079" ixy="0" ixz="0" iyy="0.124079" iyz="0" izz="0.018375"/></inertial>
    <visual><origin xyz="0 0 -0.214375" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.42875"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.214375" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.42875"/></geometry></collision>
  </link>
  <joint name="l_knee_flex" type="revolute">
    <parent link="l_thigh"/><child link="l_shank"/>
    <origin xyz="0 0 -0.42875" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.356194" effort="100" velocity="2"/>
  </joint>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.21525" rpy="0 0 0"/><mass value="3.4875"/>
      <inertia ixx="0.0560413" ixy="0" ixz="0" iyy="0.0560413" iyz="0" izz="0.00435938"/></inertial>
    <visual><origin xyz="0 0 -0.21525" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.4305"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0 0 -0.21525" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.4305"/></geometry></collision>
  </link>
  <joint name="l_ankle_flex" type="revolute">
    <parent link="l_shank"/><child link="l_ankle_link"/>
    <origin xyz="0 0 -0.4305" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.872665" upper="0.349066" effort="100" velocity="2"/>
  </joint>
  <link name="l_ankle_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_ankle_inversion" type="revolute">
    <parent link="l_ankle_link"/><child link="l_foot"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.349066" upper="0.610865" effort="100" velocity="2"/>
  </joint>
  <link name="l_foot">
    <inertial><origin xyz="0.083 0 -0.034125" rpy="0 0 0"/><mass value="1.0875"/>
      <inertia ixx="0.00126169" ixy="0" ixz="0" iyy="0.0068344" iyz="0" izz="0.00725182"/></inertial>
    <visual><origin xyz="0.083 0 -0.034125" rpy="0 0 0"/><geometry><box size="0.266 0.09625 0.06825"/></geometry><material name="skin"/></visual>
    <collision><origin xyz="0.083 0 -0.034125" rpy="0 0 0"/><geometry><box size="0.266 0.09625 0.06825"/></geometry></collision>
  </link>
</robot>
