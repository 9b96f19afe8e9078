# Head pose from depth: the original estimator against the viewpoint-normalised one
# (paper A §III-D-2, §VI-A), in the paper's setup: the RGB-D camera 57.5 cm above the
# robot root, pitched 26° down, two people about 2 m away at the far end of a table,
# heads turning (scene scenes/two_people_table.yaml: parametric heads, no data needed).
#
#   perspecta ab configs/head_pose_ab.yaml                      # the three variants, paired by frame
#   perspecta run configs/head_pose_ab.yaml --variant original
#
# Variants:
#   original             head_pose.forest on the camera's depth; depth cut raised from the
#                        release's 1.3 m to 3 m so that the people are not cut away
#   normalised           head_pose.normalise, mode robot_frame (Eq. 1-2): P on the tops of the
#                        highest blobs, the head 1 m ahead of P, axes of R
#   normalised_skeleton  head_pose.normalise, mode skeleton (Eq. 3-4): P* on the synthetic
#                        skeleton's head positions
# All use the committed models/heads.forest. For the release's trees (needs
# ../shared/data), replace `../models/heads.forest` with
# `${PERSPECTA_DATA}/fanelli-forest/trees`; for the six MakeHuman subjects of Fig. 5 / 8,
# use scene `scenes/fig8_focal_points.yaml` (configs/experiments/fig8_distance_*.yaml do both).
#
# Metrics per frame (eval.head_pose): detection, false_positives, position_error_mm,
# nose_error_mm, yaw_error_deg, pitch_error_deg, roll_error_deg, yaw_signed_error_deg,
# angle_error_deg.
perspecta: 1
description: head pose from depth, original vs viewpoint-normalised (paper A §III-D, §VI-A)
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: scenes/two_people_table.yaml, noise: true, cloud_stride: 16 }
  heads:
    plugin: head_pose.normalise
    inputs: { frame: camera.frame, skeleton: camera.skeleton }
  evaluate:
    plugin: eval.head_pose
    inputs: { heads: heads.heads, truth: camera.truth }
    params: { radius_m: 0.25 }
variants:
  original:
    heads: { plugin: head_pose.forest, params: { forest: ../models/heads.forest, max_distance_m: 3.0 } }
  normalised:
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: ../models/heads.forest } } }
  normalised_skeleton:
    heads: { plugin: head_pose.normalise, params: { mode: skeleton, inner_params: { forest: ../models/heads.forest } } }
