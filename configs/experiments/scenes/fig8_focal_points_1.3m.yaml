# configs/scenes/fig8_focal_points.yaml with the subjects at 1.3 m from the robot root: the people,
# their gaze targets and keyframes, the focal points (objects) and the table moved along x by the
# same amount; skeleton head joint noise 0.02 m per coordinate (a Kinect v1 skeleton is off by
# 2-5 cm). A value of the sweep in configs/experiments/fig8_distance_{release,own}.yaml.
name: fig8_focal_points_1.3m
frames: 60
robot: {root_height_m: 0.85}
camera:
  mount: {height_m: 0.575, tilt_deg: 26}
table:
  centre: [0.35, 0.0]
  size: [1.2, 1.0, 0.75]
  color: wood
objects:
- id: 0
  label: focal_far_left_s1
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, -0.6481, 1.2]
  frames: [0, 9]
- id: 1
  label: focal_left_s1
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, -0.366, 1.2]
  frames: [0, 9]
- id: 2
  label: focal_centre_s1
  shape: sphere
  radius: 0.02
  render: false
  position: [0.3, -0.0, 1.2]
  frames: [0, 9]
- id: 3
  label: focal_right_s1
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, 0.366, 1.2]
  frames: [0, 9]
- id: 4
  label: focal_far_right_s1
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, 0.6481, 1.2]
  frames: [0, 9]
- id: 5
  label: focal_far_left_s2
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, -0.6481, 1.16]
  frames: [10, 19]
- id: 6
  label: focal_left_s2
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, -0.366, 1.16]
  frames: [10, 19]
- id: 7
  label: focal_centre_s2
  shape: sphere
  radius: 0.02
  render: false
  position: [0.3, -0.0, 1.16]
  frames: [10, 19]
- id: 8
  label: focal_right_s2
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, 0.366, 1.16]
  frames: [10, 19]
- id: 9
  label: focal_far_right_s2
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, 0.6481, 1.16]
  frames: [10, 19]
- id: 10
  label: focal_far_left_s3
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, -0.6481, 1.22]
  frames: [20, 29]
- id: 11
  label: focal_left_s3
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, -0.366, 1.22]
  frames: [20, 29]
- id: 12
  label: focal_centre_s3
  shape: sphere
  radius: 0.02
  render: false
  position: [0.3, -0.0, 1.22]
  frames: [20, 29]
- id: 13
  label: focal_right_s3
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, 0.366, 1.22]
  frames: [20, 29]
- id: 14
  label: focal_far_right_s3
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, 0.6481, 1.22]
  frames: [20, 29]
- id: 15
  label: focal_far_left_s4
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, -0.6481, 1.15]
  frames: [30, 39]
- id: 16
  label: focal_left_s4
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, -0.366, 1.15]
  frames: [30, 39]
- id: 17
  label: focal_centre_s4
  shape: sphere
  radius: 0.02
  render: false
  position: [0.3, -0.0, 1.15]
  frames: [30, 39]
- id: 18
  label: focal_right_s4
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, 0.366, 1.15]
  frames: [30, 39]
- id: 19
  label: focal_far_right_s4
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, 0.6481, 1.15]
  frames: [30, 39]
- id: 20
  label: focal_far_left_s5
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, -0.6481, 1.21]
  frames: [40, 49]
- id: 21
  label: focal_left_s5
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, -0.366, 1.21]
  frames: [40, 49]
- id: 22
  label: focal_centre_s5
  shape: sphere
  radius: 0.02
  render: false
  position: [0.3, -0.0, 1.21]
  frames: [40, 49]
- id: 23
  label: focal_right_s5
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, 0.366, 1.21]
  frames: [40, 49]
- id: 24
  label: focal_far_right_s5
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, 0.6481, 1.21]
  frames: [40, 49]
- id: 25
  label: focal_far_left_s6
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, -0.6481, 1.17]
  frames: [50, 59]
- id: 26
  label: focal_left_s6
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, -0.366, 1.17]
  frames: [50, 59]
- id: 27
  label: focal_centre_s6
  shape: sphere
  radius: 0.02
  render: false
  position: [0.3, -0.0, 1.17]
  frames: [50, 59]
- id: 28
  label: focal_right_s6
  shape: sphere
  radius: 0.02
  render: false
  position: [0.2945, 0.366, 1.17]
  frames: [50, 59]
- id: 29
  label: focal_far_right_s6
  shape: sphere
  radius: 0.02
  render: false
  position: [0.302, 0.6481, 1.17]
  frames: [50, 59]
people:
- id: 0
  name: s1
  head:
    model: makehuman
    targets: {macrodetails/caucasian-male-young: 1.0}
  body: {yaw_deg: 180}
  position: [1.3, 0.0, 1.2]
  frames: [0, 9]
  motion:
    keyframes:
    - frame: 0
      gaze_target: [0.302, -0.6481, 1.2]
    - frame: 1
      gaze_target: [0.302, -0.6481, 1.2]
    - frame: 2
      gaze_target: [0.2945, -0.366, 1.2]
    - frame: 3
      gaze_target: [0.2945, -0.366, 1.2]
    - frame: 4
      gaze_target: [0.3, -0.0, 1.2]
    - frame: 5
      gaze_target: [0.3, -0.0, 1.2]
    - frame: 6
      gaze_target: [0.2945, 0.366, 1.2]
    - frame: 7
      gaze_target: [0.2945, 0.366, 1.2]
    - frame: 8
      gaze_target: [0.302, 0.6481, 1.2]
    - frame: 9
      gaze_target: [0.302, 0.6481, 1.2]
- id: 1
  name: s2
  head:
    model: makehuman
    targets: {macrodetails/caucasian-female-young: 1.0, head/head-oval: 0.5}
  body: {yaw_deg: 180}
  position: [1.3, 0.0, 1.16]
  frames: [10, 19]
  motion:
    keyframes:
    - frame: 10
      gaze_target: [0.302, -0.6481, 1.16]
    - frame: 11
      gaze_target: [0.302, -0.6481, 1.16]
    - frame: 12
      gaze_target: [0.2945, -0.366, 1.16]
    - frame: 13
      gaze_target: [0.2945, -0.366, 1.16]
    - frame: 14
      gaze_target: [0.3, -0.0, 1.16]
    - frame: 15
      gaze_target: [0.3, -0.0, 1.16]
    - frame: 16
      gaze_target: [0.2945, 0.366, 1.16]
    - frame: 17
      gaze_target: [0.2945, 0.366, 1.16]
    - frame: 18
      gaze_target: [0.302, 0.6481, 1.16]
    - frame: 19
      gaze_target: [0.302, 0.6481, 1.16]
- id: 2
  name: s3
  head:
    model: makehuman
    targets: {macrodetails/african-male-young: 1.0, nose/nose-scale-horiz-incr: 0.5}
  body: {yaw_deg: 180}
  position: [1.3, 0.0, 1.22]
  frames: [20, 29]
  motion:
    keyframes:
    - frame: 20
      gaze_target: [0.302, -0.6481, 1.22]
    - frame: 21
      gaze_target: [0.302, -0.6481, 1.22]
    - frame: 22
      gaze_target: [0.2945, -0.366, 1.22]
    - frame: 23
      gaze_target: [0.2945, -0.366, 1.22]
    - frame: 24
      gaze_target: [0.3, -0.0, 1.22]
    - frame: 25
      gaze_target: [0.3, -0.0, 1.22]
    - frame: 26
      gaze_target: [0.2945, 0.366, 1.22]
    - frame: 27
      gaze_target: [0.2945, 0.366, 1.22]
    - frame: 28
      gaze_target: [0.302, 0.6481, 1.22]
    - frame: 29
      gaze_target: [0.302, 0.6481, 1.22]
- id: 3
  name: s4
  head:
    model: makehuman
    targets: {macrodetails/african-female-young: 1.0, head/head-round: 0.6}
  body: {yaw_deg: 180}
  position: [1.3, 0.0, 1.15]
  frames: [30, 39]
  motion:
    keyframes:
    - frame: 30
      gaze_target: [0.302, -0.6481, 1.15]
    - frame: 31
      gaze_target: [0.302, -0.6481, 1.15]
    - frame: 32
      gaze_target: [0.2945, -0.366, 1.15]
    - frame: 33
      gaze_target: [0.2945, -0.366, 1.15]
    - frame: 34
      gaze_target: [0.3, -0.0, 1.15]
    - frame: 35
      gaze_target: [0.3, -0.0, 1.15]
    - frame: 36
      gaze_target: [0.2945, 0.366, 1.15]
    - frame: 37
      gaze_target: [0.2945, 0.366, 1.15]
    - frame: 38
      gaze_target: [0.302, 0.6481, 1.15]
    - frame: 39
      gaze_target: [0.302, 0.6481, 1.15]
- id: 4
  name: s5
  head:
    model: makehuman
    targets: {macrodetails/caucasian-male-old: 1.0, head/head-square: 0.5, chin/chin-prominent-incr: 0.5}
  body: {yaw_deg: 180}
  position: [1.3, 0.0, 1.21]
  frames: [40, 49]
  motion:
    keyframes:
    - frame: 40
      gaze_target: [0.302, -0.6481, 1.21]
    - frame: 41
      gaze_target: [0.302, -0.6481, 1.21]
    - frame: 42
      gaze_target: [0.2945, -0.366, 1.21]
    - frame: 43
      gaze_target: [0.2945, -0.366, 1.21]
    - frame: 44
      gaze_target: [0.3, -0.0, 1.21]
    - frame: 45
      gaze_target: [0.3, -0.0, 1.21]
    - frame: 46
      gaze_target: [0.2945, 0.366, 1.21]
    - frame: 47
      gaze_target: [0.2945, 0.366, 1.21]
    - frame: 48
      gaze_target: [0.302, 0.6481, 1.21]
    - frame: 49
      gaze_target: [0.302, 0.6481, 1.21]
- id: 5
  name: s6
  head:
    model: makehuman
    targets: {macrodetails/caucasian-female-old: 0.8, nose/nose-scale-depth-incr: 0.6, head/head-fat-incr: 0.4}
  body: {yaw_deg: 180}
  position: [1.3, 0.0, 1.17]
  frames: [50, 59]
  motion:
    keyframes:
    - frame: 50
      gaze_target: [0.302, -0.6481, 1.17]
    - frame: 51
      gaze_target: [0.302, -0.6481, 1.17]
    - frame: 52
      gaze_target: [0.2945, -0.366, 1.17]
    - frame: 53
      gaze_target: [0.2945, -0.366, 1.17]
    - frame: 54
      gaze_target: [0.3, -0.0, 1.17]
    - frame: 55
      gaze_target: [0.3, -0.0, 1.17]
    - frame: 56
      gaze_target: [0.2945, 0.366, 1.17]
    - frame: 57
      gaze_target: [0.2945, 0.366, 1.17]
    - frame: 58
      gaze_target: [0.302, 0.6481, 1.17]
    - frame: 59
      gaze_target: [0.302, 0.6481, 1.17]
truth: {skeleton_noise_m: 0.02}
