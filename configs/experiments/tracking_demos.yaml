# Paper B §III-IV on the 5 synthetic demonstrations (sensor.synthetic_demo: a textured box
# with a dark marker carried over a cluttered table, 640x480 at 30 fps, Kinect-like depth
# and colour noise, 875 frames with ground truth). Every tracker starts from the
# demonstrator's selection on the first frame of each demonstration; pose.rgbd_object
# (Eq. 6-8) runs on each tracker's output. Results: docs/tracking.md (asserted by
# tests/integration/test_experiments.cpp).
#
#   perspecta ab configs/experiments/tracking_demos.yaml
#
# Variants (the source is recorded once, every variant sees the same frames):
#   weighted          tracker.weighted_template, the paper's (θ = 2, Δ = ∇ = 5 cm; baseline)
#   unweighted        tracker.template: the same without depth weights (the drift of §III)
#   csrt, kcf         OpenCV contrib's trackers (colour only)
#   pose_on_truth     the pose method alone: pose.rgbd_object on the true track (Eq. 8 image axis)
#   pose_on_truth_surface_axis   the same with the principal axis measured on the surface
# and the sweep: the weighted tracker with search regions θ = 1.5, 3 and 4 template sizes.
perspecta: 1
description: paper B tracking and pose on the synthetic demonstrations; weighted vs unweighted, CSRT, KCF, the pose method alone, the search region θ
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_demo
    params: { demonstrations: 5, clutter_objects: 16, noise: true, cloud_stride: 16 }
  tracker:
    plugin: tracker.weighted_template
    inputs: { frame: camera.frame, init: camera.selection }
    params: { theta: 2.0, delta_near_m: 0.05, delta_far_m: 0.05 }
  pose:
    plugin: pose.rgbd_object
    inputs: { frame: camera.frame, track: tracker.track }
    params: { zetas: [2, 5, 8, 14, 20], gaussian_sigma_px: 2.0 }
  evaluate:
    plugin: eval.tracking
    inputs: { track: tracker.track, truth_track: camera.truth_track, pose: pose.pose, truth_pose: camera.truth_pose }
    params: { lost_px: 10 }
variants:
  weighted:   {}
  unweighted: { tracker: { plugin: tracker.template, params: { theta: 2.0 } } }
  csrt:       { tracker: { plugin: tracker.opencv, params: { algorithm: csrt } } }
  kcf:        { tracker: { plugin: tracker.opencv, params: { algorithm: kcf } } }
  pose_on_truth:
    pose: { inputs: { track: camera.truth_track } }
  pose_on_truth_surface_axis:
    pose: { inputs: { track: camera.truth_track }, params: { axis: surface } }
sweep: { node: tracker, param: theta, values: [1.5, 3.0, 4.0] }
