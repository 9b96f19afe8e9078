# Bad input (issue 11): a room and a table with objects, nobody there.
name: bad_input_no_person
frames: 3
robot: { root_height_m: 0.85 }
camera: { mount: { height_m: 0.575, tilt_deg: 26 } }
room: { centre: [1.5, 0.0], size: [6.0, 5.0, 3.0] }
table: { centre: [1.05, 0.0], size: [1.2, 1.2, 0.75], color: wood }
objects:
  - { id: 0, label: cup, shape: cylinder, radius: 0.04, height: 0.10, on_table: true, position: [0.90, 0.20], color: orange }
  - { id: 1, label: bottle, shape: cylinder, radius: 0.035, height: 0.22, on_table: true, position: [1.05, -0.15],
      color: green }
