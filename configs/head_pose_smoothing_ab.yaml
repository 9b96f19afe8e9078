# Head poses smoothed over time (head_pose.smooth: a constant-velocity Kalman filter on each
# person's head centre and orientation, ids kept across frames) against the raw estimator,
# on the same frames of the demo scene (scenes/two_people_table.yaml: two people about 2 m
# away, heads turning between objects on the table; noise on; no data needed).
#
#   perspecta ab configs/head_pose_smoothing_ab.yaml      # raw vs smoothed, paired by frame
#
# Both variants run the same graph: head_pose.normalise (committed models/heads.forest) ->
# head_pose.smooth; `raw` evaluates the normaliser's heads, `smoothed` the filter's.
# Metrics per frame (eval.head_pose): detection, false_positives, angle_error_deg,
# yaw_error_deg, pitch_error_deg, position_error_mm, ... (docs/head_pose.md).
perspecta: 1
description: head-pose smoothing (head_pose.smooth) against the raw viewpoint-normalised forest
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: scenes/two_people_table.yaml, noise: true, cloud_stride: 16 }
  heads:
    plugin: head_pose.normalise
    inputs: { frame: camera.frame }
  smooth:
    plugin: head_pose.smooth
    inputs: { heads: heads.heads }
  evaluate:
    plugin: eval.head_pose
    inputs: { heads: smooth.heads, truth: camera.truth }
    params: { radius_m: 0.25 }
variants:
  raw:
    evaluate: { inputs: { heads: heads.heads, truth: camera.truth } }
  smoothed:
    evaluate: { inputs: { heads: smooth.heads, truth: camera.truth } }
