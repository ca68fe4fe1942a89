start_state:
  joint_state: {name: [j1, j2], position: [0.1, 0.0]}
goal_constraints: [{joint_constraints: []}]
