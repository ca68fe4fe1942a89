<?xml version="1.0"?>
<!--
  anthroplan: "bomb_robot" - the bomb-disposal robot of Ching & Badler, "Fast Motion Planning for
  Anthropometric Figures with Many Degrees of Freedom" (the paper's Figures 1 and 2: tracked transport unit,
  3-DOF waist, torso, two 7-DOF arms with grippers, 2-DOF head with a camera). 19 revolute joints.

  SOURCE OF DIMENSIONS: the paper gives the structure (its figures) but no dimensions. The sizes here
  are this project's choices, scaled to a person-sized tracked EOD robot:
    transport body 0.90 x 0.60 x 0.35 m (bottom 0.08 m above the floor, top at 0.43 m);
    tracks 1.00 x 0.14 x 0.28 m on both sides (centres y = +-0.37 m, bottoms at z = 0): overall width 0.88 m;
    waist turret r 0.15 m, 0.15 m high, centred 0.30 m in front of the transport centre (flush with its
    front end, as on EOD robots whose manipulator sits at the front), so that the torso bending forward
    leans out over the front: waist pitch axis at 0.58 m; with every other joint 0 the torso can bend
    forward (waist_pitch) to 1.1 rad without self-collision (limit 1.2 rad);
    torso 0.26 x 0.40 x 0.47 m; shoulders at 1.00 m, +-0.27 m from the midline;
    arm: upper arm 0.30 m, elbow to wrist 0.26 m, wrist to flange 0.06 m, gripper palm 0.06 m,
    fingers 0.08 m (reach shoulder to finger tips ~0.79 m); camera top at ~1.39 m (overall height ~1.4 m).
  Joint limits: rounded values typical of 7-DOF industrial / research arms (e.g. Mitsubishi PA-10,
    KUKA LBR: about +-170 deg on the roll joints, +-110 to 120 deg on the bending joints).
  Conventions: metres, radians, URDF rpy; x forward, y left, z up. Root link "transport", its origin on
    the floor under the transport centre (track bottoms at z = 0); no joint to the world: the planner adds
    a planar base (base_x, base_y, base_yaw) in front of it.
  Waist: waist_yaw (z), waist_pitch (y, positive bends the torso forward, up to 1.2 rad), waist_roll (x).
  Arms (r_arm_1..7, l_arm_1..7): 1 pitch (y), 2 roll (x; positive swings the arm outwards),
    3 yaw (along the upper arm), 4 elbow pitch (positive folds the forearm up), 5 roll along the forearm,
    6 wrist pitch, 7 roll along the tool axis; the left arm mirrors the right (roll/yaw axes negated).
  All joints 0: upper arms hanging down, forearms and grippers pointing forward (elbows at 90 deg),
    camera looking forward. Fingers are fixed links (not degrees of freedom).
  Joint order (depth-first, document order): waist, right arm, left arm, head.
-->
<robot name="bomb_robot">
  <material name="olive"><color rgba="0.35 0.40 0.20 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <link name="transport">
    <inertial><origin xyz="0 0 0.255" rpy="0 0 0"/><mass value="120"/>
      <inertia ixx="4.825" ixy="0" ixz="0" iyy="9.325" iyz="0" izz="11.7"/></inertial>
    <visual><origin xyz="0 0 0.255" rpy="0 0 0"/><geometry><box size="0.9 0.6 0.35"/></geometry><material name="olive"/></visual>
    <collision><origin xyz="0 0 0.255" rpy="0 0 0"/><geometry><box size="0.9 0.6 0.35"/></geometry></collision>
  </link>
  <joint name="r_track_joint" type="fixed">
    <parent link="transport"/><child link="r_track"/>
    <origin xyz="0 -0.37 0.14" rpy="0 0 0"/>
  </joint>
  <link name="r_track">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="25"/>
      <inertia ixx="0.204167" ixy="0" ixz="0" iyy="2.24667" iyz="0" izz="2.12417"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="1 0.14 0.28"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="1 0.14 0.28"/></geometry></collision>
  </link>
  <joint name="l_track_joint" type="fixed">
    <parent link="transport"/><child link="l_track"/>
    <origin xyz="0 0.37 0.14" rpy="0 0 0"/>
  </joint>
  <link name="l_track">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="25"/>
      <inertia ixx="0.204167" ixy="0" ixz="0" iyy="2.24667" iyz="0" izz="2.12417"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="1 0.14 0.28"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="1 0.14 0.28"/></geometry></collision>
  </link>

  <!-- waist: turret on the transport, then pitch and roll at the top of the turret -->
  <joint name="waist_yaw" type="revolute">
    <parent link="transport"/><child link="waist_turret"/>
    <origin xyz="0.3 0 0.43" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="waist_turret">
    <inertial><origin xyz="0 0 0.075" rpy="0 0 0"/><mass value="12"/>
      <inertia ixx="0.09" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.135"/></inertial>
    <visual><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.15" length="0.15"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.075" rpy="0 0 0"/><geometry><cylinder radius="0.15" length="0.15"/></geometry></collision>
  </link>
  <joint name="waist_pitch" type="revolute">
    <parent link="waist_turret"/><child link="waist_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="1.2" effort="100" velocity="2"/>
  </joint>
  <link name="waist_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="waist_roll" type="revolute">
    <parent link="waist_link"/><child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.436332" upper="0.436332" effort="100" velocity="2"/>
  </joint>
  <link name="torso">
    <inertial><origin xyz="0 0 0.265" rpy="0 0 0"/><mass value="30"/>
      <inertia ixx="0.95225" ixy="0" ixz="0" iyy="0.72125" iyz="0" izz="0.569"/></inertial>
    <visual><origin xyz="0 0 0.265" rpy="0 0 0"/><geometry><box size="0.26 0.4 0.47"/></geometry><material name="olive"/></visual>
    <collision><origin xyz="0 0 0.265" rpy="0 0 0"/><geometry><box size="0.26 0.4 0.47"/></geometry></collision>
  </link>

  <!-- right arm (7 DOF) and gripper -->
  <joint name="r_arm_1" type="revolute">
    <parent link="torso"/><child link="r_link1"/>
    <origin xyz="0 -0.27 0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.879793" upper="1.22173" effort="100" velocity="2"/>
  </joint>
  <link name="r_link1">
    <inertial><origin xyz="0 0 0" rpy="1.570796 0 0"/><mass value="3"/>
      <inertia ixx="0.00676875" ixy="0" ixz="0" iyy="0.00676875" iyz="0" izz="0.0063375"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.065" length="0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.065" length="0.12"/></geometry></collision>
  </link>
  <joint name="r_arm_2" type="revolute">
    <parent link="r_link1"/><child link="r_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.349066" upper="1.745329" effort="100" velocity="2"/>
  </joint>
  <link name="r_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="r_arm_3" type="revolute">
    <parent link="r_link2"/><child link="r_link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="r_link3">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="4"/>
      <inertia ixx="0.0250333" ixy="0" ixz="0" iyy="0.0250333" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry></collision>
  </link>
  <joint name="r_arm_4" type="revolute">
    <parent link="r_link3"/><child link="r_link4"/>
    <origin xyz="0 0 -0.3" rpy="0 1.570796 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.570796" upper="1.047198" effort="100" velocity="2"/>
  </joint>
  <link name="r_link4">
    <inertial><origin xyz="0 0 0.06" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.0034125" ixy="0" ixz="0" iyy="0.0034125" iyz="0" izz="0.002025"/></inertial>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <joint name="r_arm_5" type="revolute">
    <parent link="r_link4"/><child link="r_link5"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="r_link5">
    <inertial><origin xyz="0 0 0.07" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.00305" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.0012"/></inertial>
    <visual><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.14"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.14"/></geometry></collision>
  </link>
  <joint name="r_arm_6" type="revolute">
    <parent link="r_link5"/><child link="r_link6"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.919862" upper="1.919862" effort="100" velocity="2"/>
  </joint>
  <link name="r_link6">
    <inertial><origin xyz="0 0 0" rpy="1.570796 0 0"/><mass value="1"/>
      <inertia ixx="0.001075" ixy="0" ixz="0" iyy="0.001075" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.04" length="0.09"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.04" length="0.09"/></geometry></collision>
  </link>
  <joint name="r_arm_7" type="revolute">
    <parent link="r_link6"/><child link="r_link7"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="r_link7">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.000190625" ixy="0" ixz="0" iyy="0.000190625" iyz="0" izz="0.00030625"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry></collision>
  </link>
  <joint name="r_gripper_joint" type="fixed">
    <parent link="r_link7"/><child link="r_gripper"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper">
    <inertial><origin xyz="0 0 0.03" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.0012"/></inertial>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.06"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.06"/></geometry></collision>
  </link>
  <joint name="r_finger1_joint" type="fixed">
    <parent link="r_gripper"/><child link="r_finger1"/>
    <origin xyz="0 0.04 0.06" rpy="0 0 0"/>
  </joint>
  <link name="r_finger1">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="0.1"/>
      <inertia ixx="5.52083e-05" ixy="0" ixz="0" iyy="6.66667e-05" iyz="0" izz="1.52083e-05"/></inertial>
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry></collision>
  </link>
  <joint name="r_finger2_joint" type="fixed">
    <parent link="r_gripper"/><child link="r_finger2"/>
    <origin xyz="0 -0.04 0.06" rpy="0 0 0"/>
  </joint>
  <link name="r_finger2">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="0.1"/>
      <inertia ixx="5.52083e-05" ixy="0" ixz="0" iyy="6.66667e-05" iyz="0" izz="1.52083e-05"/></inertial>
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry></collision>
  </link>

  <!-- left arm (7 DOF) and gripper -->
  <joint name="l_arm_1" type="revolute">
    <parent link="torso"/><child link="l_link1"/>
    <origin xyz="0 0.27 0.42" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.879793" upper="1.22173" effort="100" velocity="2"/>
  </joint>
  <link name="l_link1">
    <inertial><origin xyz="0 0 0" rpy="1.570796 0 0"/><mass value="3"/>
      <inertia ixx="0.00676875" ixy="0" ixz="0" iyy="0.00676875" iyz="0" izz="0.0063375"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.065" length="0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.065" length="0.12"/></geometry></collision>
  </link>
  <joint name="l_arm_2" type="revolute">
    <parent link="l_link1"/><child link="l_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349066" upper="1.745329" effort="100" velocity="2"/>
  </joint>
  <link name="l_link2">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial>
  </link>
  <joint name="l_arm_3" type="revolute">
    <parent link="l_link2"/><child link="l_link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="l_link3">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="4"/>
      <inertia ixx="0.0250333" ixy="0" ixz="0" iyy="0.0250333" iyz="0" izz="0.005"/></inertial>
    <visual><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.26"/></geometry></collision>
  </link>
  <joint name="l_arm_4" type="revolute">
    <parent link="l_link3"/><child link="l_link4"/>
    <origin xyz="0 0 -0.3" rpy="0 1.570796 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.570796" upper="1.047198" effort="100" velocity="2"/>
  </joint>
  <link name="l_link4">
    <inertial><origin xyz="0 0 0.06" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.0034125" ixy="0" ixz="0" iyy="0.0034125" iyz="0" izz="0.002025"/></inertial>
    <visual><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.12"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.06" rpy="0 0 0"/><geometry><cylinder radius="0.045" length="0.12"/></geometry></collision>
  </link>
  <joint name="l_arm_5" type="revolute">
    <parent link="l_link4"/><child link="l_link5"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="l_link5">
    <inertial><origin xyz="0 0 0.07" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.00305" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.0012"/></inertial>
    <visual><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.14"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.14"/></geometry></collision>
  </link>
  <joint name="l_arm_6" type="revolute">
    <parent link="l_link5"/><child link="l_link6"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.919862" upper="1.919862" effort="100" velocity="2"/>
  </joint>
  <link name="l_link6">
    <inertial><origin xyz="0 0 0" rpy="1.570796 0 0"/><mass value="1"/>
      <inertia ixx="0.001075" ixy="0" ixz="0" iyy="0.001075" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.04" length="0.09"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0" rpy="1.570796 0 0"/><geometry><cylinder radius="0.04" length="0.09"/></geometry></collision>
  </link>
  <joint name="l_arm_7" type="revolute">
    <parent link="l_link6"/><child link="l_link7"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="l_link7">
    <inertial><origin xyz="0 0 0.015" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.000190625" ixy="0" ixz="0" iyy="0.000190625" iyz="0" izz="0.00030625"/></inertial>
    <visual><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry></collision>
  </link>
  <joint name="l_gripper_joint" type="fixed">
    <parent link="l_link7"/><child link="l_gripper"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
  <link name="l_gripper">
    <inertial><origin xyz="0 0 0.03" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.0012"/></inertial>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.06"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><box size="0.06 0.12 0.06"/></geometry></collision>
  </link>
  <joint name="l_finger1_joint" type="fixed">
    <parent link="l_gripper"/><child link="l_finger1"/>
    <origin xyz="0 0.04 0.06" rpy="0 0 0"/>
  </joint>
  <link name="l_finger1">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="0.1"/>
      <inertia ixx="5.52083e-05" ixy="0" ixz="0" iyy="6.66667e-05" iyz="0" izz="1.52083e-05"/></inertial>
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry></collision>
  </link>
  <joint name="l_finger2_joint" type="fixed">
    <parent link="l_gripper"/><child link="l_finger2"/>
    <origin xyz="0 -0.04 0.06" rpy="0 0 0"/>
  </joint>
  <link name="l_finger2">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="0.1"/>
      <inertia ixx="5.52083e-05" ixy="0" ixz="0" iyy="6.66667e-05" iyz="0" izz="1.52083e-05"/></inertial>
    <visual><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0 0 0.04" rpy="0 0 0"/><geometry><box size="0.04 0.015 0.08"/></geometry></collision>
  </link>

  <!-- head: pan on top of the torso, tilt at the top of the neck post, camera box -->
  <joint name="head_pan" type="revolute">
    <parent link="torso"/><child link="neck"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="100" velocity="2"/>
  </joint>
  <link name="neck">
    <inertial><origin xyz="0 0 0.08" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.00253333" ixy="0" ixz="0" iyy="0.00253333" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="0 0 0.08" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.16"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.08" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.16"/></geometry></collision>
  </link>
  <joint name="head_tilt" type="revolute">
    <parent link="neck"/><child link="camera"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.785398" upper="1.22173" effort="100" velocity="2"/>
  </joint>
  <link name="camera">
    <inertial><origin xyz="0.02 0 0.06" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.0073" ixy="0" ixz="0" iyy="0.00305" iyz="0" izz="0.00785"/></inertial>
    <visual><origin xyz="0.02 0 0.06" rpy="0 0 0"/><geometry><box size="0.12 0.22 0.1"/></geometry><material name="black"/></visual>
    <collision><origin xyz="0.02 0 0.06" rpy="0 0 0"/><geometry><box size="0.12 0.22 0.1"/></geometry></collision>
  </link>
</robot>
