# A cluttered corner for the human (MoveIt planning-scene YAML), generated once with a fixed seed:
# a shelf in front, a beam overhead, 28 boxes, cylinders and balls around the figure. Metres.
name: cluttered_room
world:
  collision_objects:
    - id: floor
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [4.0000, 4.0000, 0.1000]}]
      primitive_poses: [{position: [0.0000, 0.0000, -0.0600], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: shelf_board_0
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.3500, 1.2000, 0.0200]}]
      primitive_poses: [{position: [0.7500, 0.0000, 0.6000], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: shelf_board_1
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.3500, 1.2000, 0.0200]}]
      primitive_poses: [{position: [0.7500, 0.0000, 1.0000], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: shelf_board_2
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.3500, 1.2000, 0.0200]}]
      primitive_poses: [{position: [0.7500, 0.0000, 1.4000], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: shelf_left
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.3500, 0.0200, 1.5000]}]
      primitive_poses: [{position: [0.7500, 0.6100, 0.7500], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: shelf_right
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.3500, 0.0200, 1.5000]}]
      primitive_poses: [{position: [0.7500, -0.6100, 0.7500], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: beam
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1500, 2.5000, 0.1500]}]
      primitive_poses: [{position: [0.2000, 0.0000, 2.0500], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_0
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1533, 0.1919, 0.1458]}]
      primitive_poses: [{position: [0.0893, -0.7029, 0.3689], orientation: [0.000000, 0.000000, 0.343530, 0.939142]}]
    - id: clutter_1
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.1426, 0.0541]}]
      primitive_poses: [{position: [-0.1195, 0.5069, 0.8231], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_2
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0560]}]
      primitive_poses: [{position: [-0.6676, 0.3836, 1.1916], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_3
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.1640, 0.0238]}]
      primitive_poses: [{position: [-0.1499, 0.8045, 0.6539], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_4
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0692]}]
      primitive_poses: [{position: [-0.2819, 0.9756, 1.5057], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_5
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1735, 0.1383, 0.0859]}]
      primitive_poses: [{position: [-0.7043, -0.3108, 1.7839], orientation: [0.000000, 0.000000, -0.928939, 0.370233]}]
    - id: clutter_6
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.3498, 0.0508]}]
      primitive_poses: [{position: [-0.6691, -0.0515, 0.4740], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_7
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0761]}]
      primitive_poses: [{position: [0.0824, -1.2288, 1.0871], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_8
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0774]}]
      primitive_poses: [{position: [0.1506, -1.2803, 0.8863], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_9
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1906, 0.1909, 0.1984]}]
      primitive_poses: [{position: [-0.2875, -1.1305, 1.4691], orientation: [0.000000, 0.000000, -0.616715, 0.787187]}]
    - id: clutter_10
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1176, 0.1537, 0.1774]}]
      primitive_poses: [{position: [-0.5578, 1.0055, 1.8435], orientation: [0.000000, 0.000000, 0.141066, 0.990000]}]
    - id: clutter_11
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0502]}]
      primitive_poses: [{position: [-0.7552, -0.4727, 1.6847], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_12
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.1840, 0.0297]}]
      primitive_poses: [{position: [-0.3480, 0.6332, 1.3200], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_13
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0731]}]
      primitive_poses: [{position: [-0.6833, -0.2103, 1.3209], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_14
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0782]}]
      primitive_poses: [{position: [0.3787, 0.9548, 1.2349], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_15
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1486, 0.1716, 0.1307]}]
      primitive_poses: [{position: [0.2782, -0.6354, 0.9060], orientation: [0.000000, 0.000000, 0.530996, 0.847374]}]
    - id: clutter_16
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1385, 0.1398, 0.0557]}]
      primitive_poses: [{position: [0.4529, -0.0016, 0.6923], orientation: [0.000000, 0.000000, 0.232638, 0.972563]}]
    - id: clutter_17
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.2216, 0.0287]}]
      primitive_poses: [{position: [-0.0851, -0.4630, 1.6155], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_18
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0889]}]
      primitive_poses: [{position: [-0.0515, -0.5226, 0.6514], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_19
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1312, 0.0815, 0.1533]}]
      primitive_poses: [{position: [0.3818, -0.4413, 0.7569], orientation: [0.000000, 0.000000, 0.890646, 0.454697]}]
    - id: clutter_20
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.3460, 0.0441]}]
      primitive_poses: [{position: [1.2387, 0.0336, 1.6055], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_21
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1924, 0.1662, 0.1608]}]
      primitive_poses: [{position: [-0.4527, 0.7716, 0.8422], orientation: [0.000000, 0.000000, -0.865843, 0.500317]}]
    - id: clutter_22
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1794, 0.1941, 0.1777]}]
      primitive_poses: [{position: [-0.1899, 1.1319, 0.4930], orientation: [0.000000, 0.000000, 0.983690, 0.179875]}]
    - id: clutter_23
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.1001, 0.1633, 0.1193]}]
      primitive_poses: [{position: [-0.0623, -0.5165, 0.9283], orientation: [0.000000, 0.000000, -0.972197, 0.234166]}]
    - id: clutter_24
      header: {frame_id: world}
      primitives: [{type: box, dimensions: [0.0649, 0.1779, 0.0961]}]
      primitive_poses: [{position: [0.6345, 0.9240, 1.0161], orientation: [0.000000, 0.000000, 0.991590, 0.129421]}]
    - id: clutter_25
      header: {frame_id: world}
      primitives: [{type: cylinder, dimensions: [0.3250, 0.0214]}]
      primitive_poses: [{position: [-0.8890, -0.3431, 1.3438], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_26
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0481]}]
      primitive_poses: [{position: [-0.6111, -0.7492, 0.6690], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
    - id: clutter_27
      header: {frame_id: world}
      primitives: [{type: sphere, dimensions: [0.0309]}]
      primitive_poses: [{position: [1.0720, -0.0765, 0.5843], orientation: [0.000000, 0.000000, 0.000000, 1.000000]}]
