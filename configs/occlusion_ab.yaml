# Level-1 tracers compared on the same frames (issue 12): Algorithm 1 (the paper's voxel
# traversal), OctoMap castRay, Algorithm 1 inside the field of view, and the surface
# march against the observed surface of Ω. The demo scene (two people, six objects, a
# cereal box, a toy car driving behind it) with all 90 frames and depth noise; heads and
# objects from the scene's truth, so the tracers alone differ.
#
#   perspecta ab  configs/occlusion_ab.yaml                 # all four variants, paired by frame
#   perspecta run configs/occlusion_ab.yaml --variant surface_march
#
# Curation: the demo scene was built so that voxel tracers can agree with its truth
# (hidden objects blocked 0.15 m or more before their surface, visible ones 3 cm clear):
# the accuracy table in docs/perspective_taking.md adds 100 generated, uncurated scenes.
perspecta: 1
description: level-1 tracers (voxel traversal, octomap, field of view, surface march) on the demo scene, against ground truth
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: scenes/two_people_table.yaml, frames: 90, noise: true }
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
