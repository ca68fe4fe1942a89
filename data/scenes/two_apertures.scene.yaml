# The paper's Figure 7: a wall 0.5 m in front of the human with two apertures at shoulder height
# (y in [-0.37, -0.04] and [0.04, 0.37], z in [1.25, 1.61]). MoveIt planning-scene YAML, metres.
name: two_apertures
world:
  collision_objects:
    - id: floor
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [4, 4, 0.1]}]
      primitive_poses: [{position: [0, 0, -0.06], orientation: [0, 0, 0, 1]}]
    - id: wall
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.100, 3.000, 1.250]}  # wall_below
        - {type: box, dimensions: [0.100, 3.000, 0.590]}  # wall_above
        - {type: box, dimensions: [0.100, 1.130, 0.360]}  # wall_right
        - {type: box, dimensions: [0.100, 0.080, 0.360]}  # wall_middle
        - {type: box, dimensions: [0.100, 1.130, 0.360]}  # wall_left
      primitive_poses:
        - {position: [0.550, 0.000, 0.625], orientation: [0, 0, 0, 1]}
        - {position: [0.550, 0.000, 1.905], orientation: [0, 0, 0, 1]}
        - {position: [0.550, -0.935, 1.430], orientation: [0, 0, 0, 1]}
        - {position: [0.550, 0.000, 1.430], orientation: [0, 0, 0, 1]}
        - {position: [0.550, 0.935, 1.430], orientation: [0, 0, 0, 1]}
