# The distance sweep with the release's trees (docs/head_pose.md, "Release trees through perspecta ab").
# Paper A §VI-A / §VI-C, Fig. 5 and Fig. 8 in simulation with the release's trees (needs
# ${PERSPECTA_DATA}/makehuman and .../fanelli-forest/trees): six MakeHuman subjects in turn
# look at five focal points (about ±33°, ±20°, 0°), two frames each (60 frames); the camera 57.5 cm above the robot root, pitched 26° down;
# Kinect-like depth noise; a Kinect v1-like skeleton head joint (2 cm per coordinate).
# The subjects' distance from the robot root is the scene: `sweep:` over the camera's scene
# (configs/experiments/scenes/fig8_focal_points_<d>m.yaml, the subjects at d m). The camera is
# a source, so `perspecta ab` runs the graph once per value (the source re-created, its
# frames recorded once and replayed into the three variants; DIR/sweep/scene=..._<d>m.yaml/).
# The runtime seeds a node from the run's seed and its name, so every distance gets the same
# noise draw. One value alone: --variants scene=scenes/fig8_focal_points_1.0m.yaml (the
# same run as in the whole sweep; Fig8ReleaseAb runs it).
#
#   perspecta ab configs/experiments/fig8_distance_release.yaml --out DIR
#   perspecta-head-pose-experiments --from-ab DIR --docs docs    # the tables of docs/head_pose.md
#
# Variants: original (head_pose.forest, depth cut raised from the release's 1.3 m to 3 m so
# that the subjects are not cut away; the baseline), normalised (head_pose.normalise,
# robot_frame, Eq. 1-2), normalised_skeleton (P* on the skeleton's head, Eq. 3-4). Metrics per
# frame (eval): detection, yaw_error_deg, pitch_error_deg, position_error_mm and
# horizontal_error_deg, the Fig. 8 error: |azimuth| (Eq. 13) of the focal point looked at in
# the estimated head frame (Eq. 14). Frame k is subject k / 10 looking at focal point (k % 10) / 2.
perspecta: 1
description: Fig. 5 / Fig. 8 at 1.0, 1.3, 1.6, 2.0, 2.4 m, the release's trees, original vs normalised
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: scenes/fig8_focal_points_1.0m.yaml, noise: true, cloud_stride: 16 }
  heads:
    plugin: head_pose.forest
    inputs: { frame: camera.frame }
    params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees", max_distance_m: 3.0 }
  eval:
    plugin: eval.head_pose
    inputs: { heads: heads.heads, truth: camera.truth }
    params: { radius_m: 0.25, focal_prefix: focal_ }
sweep:
  node: camera
  param: scene
  values:
    - scenes/fig8_focal_points_1.0m.yaml
    - scenes/fig8_focal_points_1.3m.yaml
    - scenes/fig8_focal_points_1.6m.yaml
    - scenes/fig8_focal_points_2.0m.yaml
    - scenes/fig8_focal_points_2.4m.yaml
variants:
  original: {}
  normalised:
    heads:
      plugin: head_pose.normalise
      inputs: { skeleton: camera.skeleton }
      params: { mode: robot_frame, inner_params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees" } }
  normalised_skeleton:
    heads:
      plugin: head_pose.normalise
      inputs: { skeleton: camera.skeleton }
      params: { mode: skeleton, inner_params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees" } }
