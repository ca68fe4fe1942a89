# The paper's Figures 4 and 8: an obstacle-cluttered room for the bomb-disposal robot. A dividing wall at
# x in [1.4, 1.6] has one opening (y in [-0.65, 0.65]) only 1.15 m high: the 1.39 m robot must bend forward
# to pass under its lintel. Boxes, drums and a low table stand about the room. MoveIt planning scene, metres.
name: bomb_robot_clutter
world:
  collision_objects:
    - id: floor
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [7.0, 4.4, 0.1]}]
      primitive_poses: [{position: [1.5, 0, -0.06], orientation: [0, 0, 0, 1]}]
    - id: outer_walls
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.1, 4.4, 2.4]}
        - {type: box, dimensions: [0.1, 4.4, 2.4]}
        - {type: box, dimensions: [7.0, 0.1, 2.4]}
        - {type: box, dimensions: [7.0, 0.1, 2.4]}
      primitive_poses:
        - {position: [-2.05, 0, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [5.05, 0, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [1.5, 2.25, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [1.5, -2.25, 1.2], orientation: [0, 0, 0, 1]}
    - id: dividing_wall
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.2, 1.55, 2.4]}
        - {type: box, dimensions: [0.2, 1.55, 2.4]}
        - {type: box, dimensions: [0.2, 1.3, 1.25]}
      primitive_poses:
        - {position: [1.5, 1.425, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [1.5, -1.425, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [1.5, 0, 1.775], orientation: [0, 0, 0, 1]}
    - id: crates
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.6, 0.5, 0.7]}
        - {type: box, dimensions: [0.5, 0.5, 0.5]}
        - {type: box, dimensions: [0.8, 0.4, 0.9]}
      primitive_poses:
        - {position: [0.2, 1.5, 0.35], orientation: [0, 0, 0.2588190451, 0.9659258263]}
        - {position: [-0.9, -1.6, 0.25], orientation: [0, 0, 0, 1]}
        - {position: [3.0, 1.6, 0.45], orientation: [0, 0, 0, 1]}
    - id: drums
      header: {frame_id: world}
      primitives:
        - {type: cylinder, dimensions: [0.9, 0.3]}
        - {type: cylinder, dimensions: [0.9, 0.3]}
        - {type: cylinder, dimensions: [0.9, 0.3]}
      primitive_poses:
        - {position: [0.6, -1.2, 0.45], orientation: [0, 0, 0, 1]}
        - {position: [2.6, -1.3, 0.45], orientation: [0, 0, 0, 1]}
        - {position: [4.3, 1.2, 0.45], orientation: [0, 0, 0, 1]}
    - id: low_table
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [1.0, 0.6, 0.05]}, {type: box, dimensions: [0.1, 0.5, 0.4]}, {type: box, dimensions: [0.1, 0.5, 0.4]}]
      primitive_poses:
        - {position: [-0.5, 1.3, 0.425], orientation: [0, 0, 0, 1]}
        - {position: [-0.95, 1.3, 0.2], orientation: [0, 0, 0, 1]}
        - {position: [-0.05, 1.3, 0.2], orientation: [0, 0, 0, 1]}
    - id: target_box
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.3, 0.3, 0.3]}]
      primitive_poses: [{position: [4.4, -0.6, 0.15], orientation: [0, 0, 0, 1]}]
