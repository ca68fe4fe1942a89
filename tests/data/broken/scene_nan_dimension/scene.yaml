world:
  collision_objects:
    - id: obstacle
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [.nan, 0.1, 0.1]}]
      primitive_poses: [{position: [2, 0, 0], orientation: [0, 0, 0, 1]}]
