# Paper A §VI-A on real data: the three Biwi frames shipped with the release
# (${PERSPECTA_DATA}/fanelli-forest/biwi-frames, a camera at head height facing the person)
# moved into the paper's robot camera (57.5 cm above the robot root, pitched 26° down,
# 640x480, fx = fy = 575.816) with the head 1.5, 2.0 or 2.5 m ahead horizontally
# (sensor.reproject: every valid pixel moved and splatted, the Biwi truth moved alike).
# docs/head_pose.md, "Real Biwi frames from a virtual robot camera" (asserted by
# `BiwiRobotCamera.TableThroughPerspectaAb`, tools/head_pose_experiments/test_biwi_robot_camera.cpp).
#
#   perspecta ab configs/experiments/biwi_robot_camera.yaml --out DIR
#   perspecta-head-pose-experiments --biwi-from-ab DIR --docs docs    # the table of docs/head_pose.md
#
# Variants <forest>_<method>_<d>m: forest release (the DAGM 2011 trees) or own
# (models/heads.forest); method original (head_pose.forest on the virtual image, depth cut
# raised to 3.5 m) or normalised (head_pose.normalise, robot_frame, head_tops anchors, around
# the same forest); d the distance. Metrics per frame (eval, against the moved Biwi truth):
# detection, position_error_mm (head centre), angle_error_deg (rotation between the head frames).
# Frame k is Biwi frame 00100, 00200, 00300 for k = 0, 1, 2.
#
# Why not `sweep:` over view.distance_m: `sensor.reproject` has inputs, and `perspecta ab`
# runs a sweep over a node with inputs as more variants of the baseline (the graph once per
# value only for a source's parameter, docs/ab_report.md), so a distance sweep could not be
# crossed with the four estimators; the distance is therefore in the variants' names.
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
variants:
  release_original_1.5m:   {}
  release_original_2.0m:   { view: { params: { distance_m: 2.0 } } }
  release_original_2.5m:   { view: { params: { distance_m: 2.5 } } }
  release_normalised_1.5m:
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees" } } }
  release_normalised_2.0m:
    view: { params: { distance_m: 2.0 } }
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees" } } }
  release_normalised_2.5m:
    view: { params: { distance_m: 2.5 } }
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "${PERSPECTA_DATA}/fanelli-forest/trees" } } }
  own_original_1.5m:
    heads: { params: { forest: "../../models/heads.forest" } }
  own_original_2.0m:
    view: { params: { distance_m: 2.0 } }
    heads: { params: { forest: "../../models/heads.forest" } }
  own_original_2.5m:
    view: { params: { distance_m: 2.5 } }
    heads: { params: { forest: "../../models/heads.forest" } }
  own_normalised_1.5m:
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "../../models/heads.forest" } } }
  own_normalised_2.0m:
    view: { params: { distance_m: 2.0 } }
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "../../models/heads.forest" } } }
  own_normalised_2.5m:
    view: { params: { distance_m: 2.5 } }
    heads: { plugin: head_pose.normalise, params: { mode: robot_frame, inner_params: { forest: "../../models/heads.forest" } } }
