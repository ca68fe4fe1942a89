- id: obstacle
  primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]
  primitive_poses: [{position: [2, 0, 0]}]
