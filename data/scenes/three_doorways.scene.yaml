# Three ways through a dividing wall (x in [1.9, 2.1]) for the bomb-disposal robot, so that the first-group
# linkages of the paper's Figure 3 choose different base paths (test_planner checks they do):
#   A, straight ahead (y in [-0.6, 0.6]): open below a lintel at 0.95 m. The tracks and a column of the
#     torso's smallest dimension (minimum_dimension, up to 0.73 m) pass; the upright torso (1.05 m) does not.
#   B, to the right (centre y = -1.575): a doorway 1.1 m wide up to 0.75 m, then a slot 0.39 m wide up to
#     1.7 m. A column as thick as the upright torso (upright_thickness, 0.30 m) passes the slot; the torso
#     itself (0.40 m wide, 0.26 m thick but 0.3 m ahead of the base centre) does not, at any heading.
#   C, to the left (y in [1.125, 2.325]): a full-height doorway 1.2 m wide that everything passes.
# The slot's centre lies on a cell centre of the base group's 32-cell y axis (limits [-2.4, 2.4]).
# MoveIt planning scene, metres.
name: three_doorways
world:
  collision_objects:
    - id: floor
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [6.2, 5.0, 0.1]}]
      primitive_poses: [{position: [2.0, 0, -0.06], orientation: [0, 0, 0, 1]}]
    - id: outer_walls
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.1, 5.0, 2.4]}
        - {type: box, dimensions: [0.1, 5.0, 2.4]}
        - {type: box, dimensions: [6.2, 0.1, 2.4]}
        - {type: box, dimensions: [6.2, 0.1, 2.4]}
      primitive_poses:
        - {position: [-1.1, 0, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [5.1, 0, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [2.0, 2.5, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [2.0, -2.5, 1.2], orientation: [0, 0, 0, 1]}
    - id: dividing_wall
      header: {frame_id: world}
      primitives:
        - {type: box, dimensions: [0.2, 0.325, 2.4]}   # y in [-2.45, -2.125]
        - {type: box, dimensions: [0.2, 0.355, 0.95]}  # B's slot, right side: y in [-2.125, -1.77], z in [0.75, 1.7]
        - {type: box, dimensions: [0.2, 0.355, 0.95]}  # B's slot, left side: y in [-1.38, -1.025]
        - {type: box, dimensions: [0.2, 1.1, 0.7]}     # above B: z in [1.7, 2.4]
        - {type: box, dimensions: [0.2, 0.425, 2.4]}   # y in [-1.025, -0.6]
        - {type: box, dimensions: [0.2, 1.2, 1.45]}    # A's lintel: z in [0.95, 2.4]
        - {type: box, dimensions: [0.2, 0.525, 2.4]}   # y in [0.6, 1.125]
        - {type: box, dimensions: [0.2, 0.125, 2.4]}   # y in [2.325, 2.45]
      primitive_poses:
        - {position: [2.0, -2.2875, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [2.0, -1.9475, 1.225], orientation: [0, 0, 0, 1]}
        - {position: [2.0, -1.2025, 1.225], orientation: [0, 0, 0, 1]}
        - {position: [2.0, -1.575, 2.05], orientation: [0, 0, 0, 1]}
        - {position: [2.0, -0.8125, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [2.0, 0.0, 1.675], orientation: [0, 0, 0, 1]}
        - {position: [2.0, 0.8625, 1.2], orientation: [0, 0, 0, 1]}
        - {position: [2.0, 2.3875, 1.2], orientation: [0, 0, 0, 1]}
