name: mesh_scale_zero
world:
  collision_objects:
    - id: plate
      header: {frame_id: world}
      meshes: [{resource: tri.stl, scale: [0, 0, 0]}]
      mesh_poses: [{position: [5, 5, 0], orientation: [0, 0, 0, 1]}]
