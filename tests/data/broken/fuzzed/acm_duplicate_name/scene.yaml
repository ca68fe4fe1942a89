name: acm
world:
  collision_objects:
    - id: far_box
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.2, 0.2, 0.2]}]
      primitive_poses: [{position: [5, 5, 0], orientation: [0, 0, 0, 1]}]
allowed_collision_matrix:
  entry_names: [link2, far_box, far_box]
  entry_values: [[false, true, true], [true, false, false], [true, false, false]]
