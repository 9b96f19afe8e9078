# Paper B's learners on the TRUE poses of the demonstrations (issue 15; docs/learning.md,
# Acceptance 3): no tracking, no pose estimation and no depth noise, only the source's
# variation model (spatial_variation 1.0, its default: time warp, a few cm of spatial
# variation, hand tremor). The learners get sensor.synthetic_demo's `truth_pose` per frame
# and are compared with the variation-free task (demos.synthetic_underlying, x y z), so this
# is the error the data itself leaves: the mean of 5 such demonstrations cannot be much
# closer to the task than this.
#
#   perspecta ab configs/experiments/pbd_true_poses.yaml --out DIR
#
# The sweep takes four draws of 5 demonstrations from the source's variation model: the
# demonstrations 0-4, 5-9, 10-14 and 15-19 (`first_demonstration`; demonstration k's
# variation is drawn from the node's seed and k). The source still renders every frame
# (nothing reads them here), without clutter or noise to keep that cheap.
perspecta: 1
description: PbD learners on the demonstrations' true poses (the source's variation alone), four draws of 5 demonstrations
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_demo
    params: { demonstrations: 5, first_demonstration: 0, clutter_objects: 0, noise: false, cloud_stride: 16 }
  truth:
    plugin: demos.synthetic_underlying
  learner:
    plugin: learner.hmm_keypoints
    inputs: { pose: camera.truth_pose }
  evaluate:
    plugin: eval.trajectory
    inputs: { trajectory: learner.generalised, reference_trajectory: truth.trajectory }
    params: { columns: [x, y, z] }
sweep:
  node: camera
  param: first_demonstration
  values: [0, 5, 10, 15]
variants:
  hmm_keypoints: { learner: { plugin: learner.hmm_keypoints } }
  dtw_mean:      { learner: { plugin: learner.dtw_mean } }
  gmr:           { learner: { plugin: learner.gmr } }
  promp:         { learner: { plugin: learner.promp } }
