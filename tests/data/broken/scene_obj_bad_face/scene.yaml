world:
  collision_objects:
    - id: wedge
      meshes: [{resource: bad_face.obj}]
      mesh_poses: [{position: [2, 0, 0], orientation: [0, 0, 0, 1]}]
