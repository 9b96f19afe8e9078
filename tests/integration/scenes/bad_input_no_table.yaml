# Bad input (issue 11): a room and a person, no table (and so no objects).
name: bad_input_no_table
frames: 3
robot: { root_height_m: 0.85 }
camera: { mount: { height_m: 0.575, tilt_deg: 26 } }
room: { centre: [1.5, 0.0], size: [6.0, 5.0, 3.0] }
people:
  - { id: 0, name: subject, head: { model: parametric }, body: { yaw_deg: 180 }, position: [2.0, 0.0, 1.2],
      gaze_target: [1.0, 0.0, 0.8] }
