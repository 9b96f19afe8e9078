# Bad input over the whole markerless graph (issue 11): frames 0-1 see a table with three
# objects and a person; then the robot turns away on the spot and from frame 3 on the
# camera sees only the floor and a wall: no table, no person. P must become empty, not keep
# the first frames' entries.
name: bad_input_turn_away
frames: 6
robot:
  root_height_m: 0.85
  motion:
    keyframes:
      - { frame: 0, position: [0.0, 0.0, 0.0], ypr_deg: [0, 0, 0] }
      - { frame: 1, position: [0.0, 0.0, 0.0], ypr_deg: [0, 0, 0] }
      - { frame: 3, position: [0.0, 0.0, 0.0], ypr_deg: [150, 0, 0] }
      - { frame: 5, position: [0.0, 0.0, 0.0], ypr_deg: [150, 0, 0] }
camera: { mount: { height_m: 0.575, tilt_deg: 26 } }
room: { centre: [1.5, 0.0], size: [6.0, 5.0, 3.0] }
table: { centre: [1.05, 0.0], size: [1.2, 1.2, 0.75], color: wood }
objects:
  - { id: 0, label: cup, shape: cylinder, radius: 0.04, height: 0.10, on_table: true, position: [0.90, 0.20], color: orange }
  - { id: 1, label: bottle, shape: cylinder, radius: 0.035, height: 0.22, on_table: true, position: [1.05, -0.15],
      color: green }
  - { id: 2, label: joystick, shape: box, size: [0.12, 0.12, 0.10], on_table: true, position: [1.25, 0.25], color: black }
people:
  - { id: 0, name: subject, head: { model: parametric }, body: { yaw_deg: 180 }, position: [2.0, 0.0, 1.2],
      gaze_target: [0.90, 0.20, 0.80] }
