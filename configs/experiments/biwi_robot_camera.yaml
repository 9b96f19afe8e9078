# Paper A §VI-A on real data: the three Biwi frames shipped with the release
# (${PERSPECTA_DATA}/fanelli-forest/biwi-frames, a camera at head height facing the person)
# moved into the paper's robot camera (57.5 cm above the robot root, pitched 26° down,
# 640x480, fx = fy = 575.816) with the head 1.5, 2.0 or 2.5 m ahead horizontally
# (sensor.reproject: every valid pixel moved and splatted, the Biwi truth moved alike).
# docs/head_pose.md, "Real Biwi frames from a virtual robot camera" (asserted by
# `BiwiRobotCamera.TableThroughPerspectaAb`, tools/head_pose_experiments/test_fig8_release.cpp).
#
#   perspecta ab configs/experiments/biwi_robot_camera.yaml --out DIR
#   perspecta-head-pose-experiments --biwi-from-ab DIR --docs docs    # the table of docs/head_pose.md
#
# Variants <forest>_<method>: forest release (the DAGM 2011 trees) or own
# (models/heads.forest); method original (head_pose.forest on the virtual image, depth cut
# raised to 3.5 m) or normalised (head_pose.normalise, robot_frame, head_tops anchors, around
# the same forest). The distance is a `sweep:` over view.distance_m crossed with them
# (`cross: true`: sensor.reproject has inputs, so the sweep is not an outer loop over
# recordings; every variant runs at every distance, "<forest>_<method>/distance_m=<d>", all
# on the one recording of the Biwi frames; docs/ab_report.md, "Sweeping a source").
# Metrics per frame (eval, against the moved Biwi truth): detection, position_error_mm (head
# centre), angle_error_deg (rotation between the head frames). Frame k is Biwi frame 00100,
# 00200, 00300 for k = 0, 1, 2.
perspecta: 1
description: the Biwi frames from a virtual robot camera at 1.5, 2.0, 2.5 m, release trees and the project's forest, original vs normalised
seed: 1
nodes:
  camera:
    plugin: sensor.biwi
    params: { path: "${PERSPECTA_DATA}/fanelli-forest/biwi-frames" }
  view:
    plugin: sensor.reproject
    inputs: { frame: camera.frame, truth: camera.truth }
    params: { distance_m: 1.5, height_m: 0.575, pitch_deg: 26.0 }
  heads:
    plugin: head_pose.forest
    inputs: { frame: view.frame }
    params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees", max_distance_m: 3.5 }
  eval:
    plugin: eval.head_pose
    inputs: { heads: heads.heads, truth_heads: view.truth }
    params: { radius_m: 0.25 }
sweep: { node: view, param: distance_m, values: [1.5, 2.0, 2.5], cross: true }
variants:
  release_original: {}
  release_normalised:
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees" } } }
  own_original:
    heads: { params: { forest: "../../models/heads.forest" } }
  own_normalised:
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "../../models/heads.forest" } } }
