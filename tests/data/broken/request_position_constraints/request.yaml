start_state:
  joint_state: {name: [j1, j2], position: [0.1, 0.0]}
goal_constraints:
  - joint_constraints: []
    position_constraints:
      - link_name: link2
        header: {frame_id: world}
        target_point_offset: {x: 0, y: 0, z: 0}
        weight: 1.0
