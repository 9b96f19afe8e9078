# Bad input (issue 11): no room, so no floor for calibration.floor_extrinsics; a table with
# objects and a person in front of the camera.
name: bad_input_no_floor
frames: 3
robot: { root_height_m: 0.85 }
camera: { mount: { height_m: 0.575, tilt_deg: 26 } }
room: false
table: { centre: [1.05, 0.0], size: [1.2, 1.2, 0.75], color: wood }
objects:
  - { id: 0, label: cup, shape: cylinder, radius: 0.04, height: 0.10, on_table: true, position: [0.90, 0.20], color: orange }
  - { id: 1, label: bottle, shape: cylinder, radius: 0.035, height: 0.22, on_table: true, position: [1.05, -0.15],
      color: green }
people:
  - { id: 0, name: subject, head: { model: parametric }, body: { yaw_deg: 180 }, position: [2.0, 0.0, 1.2],
      gaze_target: [0.90, 0.20, 0.80] }
