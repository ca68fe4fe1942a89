# A simple room (MoveIt planning-scene YAML): floor, walls, a table with a box on it, a low cabinet.
# Room interior x in [-1.5, 4.5], y in [-2, 2]; the floor's top is 1 cm below z = 0 (feet and tracks at
# z = 0 must not touch it). Lengths in metres.
name: simple_room
world:
  collision_objects:
    - id: floor
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [6.4, 4.4, 0.1]}]
      primitive_poses: [{position: [1.5, 0, -0.06], orientation: [0, 0, 0, 1]}]
    - id: walls
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.1, 4.4, 2.6]}
        - {type: box, dimensions: [0.1, 4.4, 2.6]}
        - {type: box, dimensions: [6.4, 0.1, 2.6]}
        - {type: box, dimensions: [6.4, 0.1, 2.6]}
      primitive_poses:
        - {position: [-1.55, 0, 1.3], orientation: [0, 0, 0, 1]}
        - {position: [4.55, 0, 1.3], orientation: [0, 0, 0, 1]}
        - {position: [1.5, 2.05, 1.3], orientation: [0, 0, 0, 1]}
        - {position: [1.5, -2.05, 1.3], orientation: [0, 0, 0, 1]}
    - id: table
      header: {frame_id: world}
      pose: {position: [0.8, 0, 0], orientation: [0, 0, 0, 1]}
      primitives:
        - {type: box, dimensions: [0.6, 1.0, 0.04]}
        - {type: cylinder, dimensions: [0.73, 0.03]}
        - {type: cylinder, dimensions: [0.73, 0.03]}
        - {type: cylinder, dimensions: [0.73, 0.03]}
        - {type: cylinder, dimensions: [0.73, 0.03]}
      primitive_poses:
        - {position: [0, 0, 0.75], orientation: [0, 0, 0, 1]}
        - {position: [0.25, 0.45, 0.365], orientation: [0, 0, 0, 1]}
        - {position: [0.25, -0.45, 0.365], orientation: [0, 0, 0, 1]}
        - {position: [-0.25, 0.45, 0.365], orientation: [0, 0, 0, 1]}
        - {position: [-0.25, -0.45, 0.365], orientation: [0, 0, 0, 1]}
    - id: parcel
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.2, 0.3, 0.15]}]
      primitive_poses: [{position: [0.9, 0.2, 0.845], orientation: [0, 0, 0.2588190451, 0.9659258263]}]
    - id: cabinet
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.5, 0.8, 0.9]}]
      primitive_poses: [{position: [2.5, 1.5, 0.45], orientation: [0, 0, 0, 1]}]
    - id: ball
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.15]}]
      primitive_poses: [{position: [2.0, -0.5, 0.15], orientation: [0, 0, 0, 1]}]
