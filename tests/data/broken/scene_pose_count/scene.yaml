world:
  collision_objects:
    - id: obstacle
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]
      primitive_poses: [{position: [2, 0, 0]}, {position: [3, 0, 0]}]
