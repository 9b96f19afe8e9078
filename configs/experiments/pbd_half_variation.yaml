# Paper B end to end at HALF the demonstration source's spatial variation (issue 15;
# docs/learning.md, Acceptance 3): configs/pbd_learning.yaml's setting, spatial_variation 0.5
# (the demonstrations wander 1-1.5 cm around the underlying trajectory), 5 rendered RGB-D
# demonstrations -> depth-weighted template tracking -> 6-D pose -> learner, against the true
# underlying trajectory (x y z, metres). configs/experiments/pbd_default_variation.yaml is the
# same graph at the source's default (1.0).
#
#   perspecta ab configs/experiments/pbd_half_variation.yaml
#
# Variants: the paper's HMM pipeline, the DTW-mean baseline, GMR and the ProMP mean.
perspecta: 1
description: PbD end to end at half the source's variation (0.5); HMM pipeline, DTW mean, GMR, ProMP against the truth
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_demo
    params: { demonstrations: 5, clutter_objects: 16, noise: true, cloud_stride: 16, spatial_variation: 0.5 }
  tracker:
    plugin: tracker.weighted_template
    inputs: { frame: camera.frame, init: camera.selection }
  pose:
    plugin: pose.rgbd_object
    inputs: { frame: camera.frame, track: tracker.track }
    params: { zetas: [2, 5, 8, 14, 20], gaussian_sigma_px: 2.0 }
  truth:
    plugin: demos.synthetic_underlying
  learner:
    plugin: learner.hmm_keypoints
    inputs: { pose: pose.pose }
  evaluate:
    plugin: eval.trajectory
    inputs: { trajectory: learner.generalised, reference_trajectory: truth.trajectory }
    params: { columns: [x, y, z] }
variants:
  hmm_keypoints: { learner: { plugin: learner.hmm_keypoints } }
  dtw_mean:      { learner: { plugin: learner.dtw_mean } }
  gmr:           { learner: { plugin: learner.gmr } }
  promp:         { learner: { plugin: learner.promp } }
