# Paper A §VI-C (first experiment), Fig. 7: a joystick to the subject's left, a toy in
# the centre, a cup to the right (scene configs/scenes/fig7_left_centre_right.yaml, all 30
# frames, Kinect-like depth noise). Level 2: spatial.left_right judges each object in the
# subject's head frame (Eq. 13-14, central within ±θ, the paper's θ = 7.5°) and eval.sides
# compares with the exact sides; level 1 (Algorithm 1) runs beside it on the same frames.
# Heads and objects from the scene's truth. Results: docs/experiments.md (asserted by
# tests/integration/test_experiments.cpp).
#
#   perspecta ab configs/experiments/level2_fig7.yaml
#
# Variants: true_heads (the baseline), and heads with the pose error of an estimator
# (truth.heads noise: 1 cm per nose-tip coordinate, 5° or 10° on each angle, seeded);
# the sweep runs the true heads at central half-widths θ of 2.5-20°.
perspecta: 1
description: level-2 left / central / right (paper A Fig. 7) with exact and noisy heads, and the central half-width θ
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: ../scenes/fig7_left_centre_right.yaml, noise: true }
  heads:
    plugin: truth.heads
    inputs: { truth: camera.truth }
  objects:
    plugin: truth.objects
    inputs: { truth: camera.truth }
  judge:
    plugin: spatial.left_right
    inputs: { heads: heads.heads, objects: objects.objects }
  eval_sides:
    plugin: eval.sides
    inputs: { sides: judge.sides, truth: camera.truth }
  visibility:
    plugin: occlusion.voxel_traversal
    inputs: { cloud: camera.cloud, heads: heads.heads, objects: objects.objects }
  eval_visibility:
    plugin: eval.visibility
    inputs: { visibility: visibility.visibility, truth: camera.truth }
variants:
  true_heads: {}
  heads_noise_5deg:  { heads: { params: { noise_position_m: 0.01, noise_angle_deg: 5 } } }
  heads_noise_10deg: { heads: { params: { noise_position_m: 0.01, noise_angle_deg: 10 } } }
sweep: { node: judge, param: theta_deg, values: [2.5, 5, 10, 20] }
