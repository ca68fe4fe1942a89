name: dup
world:
  collision_objects:
    - id: far_box
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.2, 0.2, 0.2]}]
      primitive_poses: [{position: [5, 5, 0], orientation: [0, 0, 0, 1], position: [0, 0, 0]}]
