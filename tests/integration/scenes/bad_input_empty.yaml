# Bad input (issue 11): nothing in front of the camera (no room, table or person): every
# frame's cloud is empty.
name: bad_input_empty
frames: 3
robot: { root_height_m: 0.85 }
camera: { mount: { height_m: 0.575, tilt_deg: 26 } }
room: false
