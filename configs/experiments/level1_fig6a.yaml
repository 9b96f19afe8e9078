# Paper A §VI-B, Fig. 6a: every object visible to the subject (scene configs/scenes/fig6a_all_visible.yaml,
# all 30 frames, Kinect-like depth noise). Level-1 perspective taking against the scene's
# exact visibility: the tracers get the noisy cloud and the true heads and objects, so the
# tracers alone differ. Results: docs/experiments.md (asserted by
# tests/integration/test_experiments.cpp).
#
#   perspecta ab configs/experiments/level1_fig6a.yaml
#
# Variants: voxel_traversal (Algorithm 1, the paper's; the baseline), octomap (castRay),
# field_of_view (Algorithm 1 inside the field of view), surface_march (against the
# observed surface); the sweep runs Algorithm 1 at leaf sizes ξ of 0.5-3 cm (Eq. 8;
# default 2 cm).
perspecta: 1
description: level-1 tracers and Algorithm 1's leaf size on every object visible to the subject (paper A Fig. 6a)
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: ../scenes/fig6a_all_visible.yaml, noise: true }
  heads:
    plugin: truth.heads
    inputs: { truth: camera.truth }
  objects:
    plugin: truth.objects
    inputs: { truth: camera.truth }
  visibility:
    plugin: occlusion.voxel_traversal
    inputs: { cloud: camera.cloud, heads: heads.heads, objects: objects.objects }
  eval_visibility:
    plugin: eval.visibility
    inputs: { visibility: visibility.visibility, truth: camera.truth }
variants:
  voxel_traversal: { visibility: { plugin: occlusion.voxel_traversal } }
  octomap:         { visibility: { plugin: occlusion.octomap } }
  field_of_view:   { visibility: { plugin: occlusion.field_of_view } }
  surface_march:   { visibility: { plugin: occlusion.surface_march } }
sweep: { node: visibility, param: leaf_m, values: [0.005, 0.01, 0.015, 0.03] }
