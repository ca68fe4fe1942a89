# An open crate on a stand in front of the human, for a two-handed reach into it: a floor, the stand, the
# crate's bottom and four walls (the near wall low, a lip the forearms pass over). Planning-scene YAML, metres.
name: box_reach
world:
  collision_objects:
    - id: floor
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [4, 4, 0.1]}]
      primitive_poses: [{position: [0, 0, -0.06], orientation: [0, 0, 0, 1]}]
    - id: stand
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.45, 0.6, 0.9]}]
      primitive_poses: [{position: [0.58, 0, 0.45], orientation: [0, 0, 0, 1]}]
    - id: crate
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.5, 0.64, 0.02]}
        - {type: box, dimensions: [0.02, 0.64, 0.1]}
        - {type: box, dimensions: [0.02, 0.64, 0.3]}
        - {type: box, dimensions: [0.5, 0.02, 0.3]}
        - {type: box, dimensions: [0.5, 0.02, 0.3]}
      primitive_poses:
        - {position: [0.58, 0, 0.91], orientation: [0, 0, 0, 1]}
        - {position: [0.34, 0, 0.97], orientation: [0, 0, 0, 1]}
        - {position: [0.82, 0, 1.07], orientation: [0, 0, 0, 1]}
        - {position: [0.58, 0.31, 1.07], orientation: [0, 0, 0, 1]}
        - {position: [0.58, -0.31, 1.07], orientation: [0, 0, 0, 1]}
