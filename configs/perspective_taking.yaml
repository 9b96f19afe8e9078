# Perspective taking on the built-in scene, markerless (the README's demo; paper A §III-V):
# two people at the far end of a table with six objects, a cereal box hiding some of them,
# heads turning. From the robot's RGB-D camera alone the graph finds the floor (camera
# extrinsics, §III-E), builds the map Omega (§III-B), estimates every head pose (forest +
# viewpoint normalisation, §III-D), finds, labels and tracks the objects on the table
# (§III-C), traces the lines of sight (level 1: Algorithm 1's trace against the observed
# surface, occlusion.surface_march, docs/perspective_taking.md) and judges left / central /
# right (level 2, Eq. 13), and prints P for every frame and person: each object in the
# person's head frame (Eq. 14), visible / occluded, left / central / right.
#
#   perspecta run configs/perspective_taking.yaml          # markerless (the graph below)
#   perspecta ab  configs/perspective_taking.yaml          # the same frames with stages replaced by truth
#
# The scene's ground truth is used only to score the result (eval.perception): estimated
# heads are paired with true heads by nose tip and objects by centre, and S and L are judged
# against the exact visibility and side of the TRUE object from the TRUE head, so an error of
# any stage counts; missed and spurious entries count as wrong. Variants (for `ab`):
#   markerless    the graph as written
#   true_heads    the heads from the truth (truth.heads), everything else estimated
#   true_objects  the objects from the truth (truth.objects), everything else estimated
#   truth         heads and objects from the truth: what the tracer and the judge alone cost
#   tracer_voxel  the graph as written with the voxel grid tracer of Algorithm 1
#                 (occlusion.voxel_traversal, xi 2 cm) in place of the surface march
#
# Outputs in the run folder: perception/perception.jsonl (P per frame), json/records.jsonl
# (P and the metrics), images/ (overlay, depth, top-down and each person's view).
perspecta: 1
description: markerless perspective taking on the two-people table scene (camera only), scored against ground truth
seed: 1
nodes:
  camera:
    plugin: sensor.synthetic_world
    params: { scene: scenes/two_people_table.yaml, frames: 30, noise: true }
  extrinsics:
    plugin: calibration.floor_extrinsics
    inputs: { cloud: camera.cloud, frame: camera.frame }
    params: { mode: once }
  map:
    plugin: mapping.cloud_map
    inputs: { cloud: extrinsics.cloud, frame: extrinsics.frame }
    params: { leaf_m: 0.02 }
  heads:
    plugin: head_pose.normalise
    inputs: { frame: extrinsics.frame }
    params: { mode: robot_frame, inner_params: { forest: ../models/heads.forest } }
  objects:
    plugin: objects.tabletop
    inputs: { cloud: extrinsics.cloud, heads: heads.heads }
    params: { model: ../models/objects.json }
  visibility:
    plugin: occlusion.surface_march
    inputs: { cloud: extrinsics.cloud, heads: heads.heads, objects: objects.objects }
    params: { delta_m: 0.03, head_clearance_m: 0.08 }
  sides:
    plugin: spatial.left_right
    inputs: { heads: heads.heads, objects: objects.objects }
    params: { theta_deg: 7.5 }
  perception:
    plugin: perspective.matrix
    inputs: { heads: heads.heads, objects: objects.objects, visibility: visibility.visibility, sides: sides.sides }
  views:
    plugin: perspective.mental_rotation
    inputs: { cloud: map.map, heads: heads.heads }
    params: { width: 640, height: 480, horizontal_fov_deg: 90 }
  true_heads:
    plugin: truth.heads
    inputs: { truth: camera.truth }
  true_objects:
    plugin: truth.objects
    inputs: { truth: camera.truth }
  evaluate:
    plugin: eval.perception
    inputs: { perception: perception.perception, heads: heads.heads, objects: objects.objects, truth: camera.truth }
  images:
    plugin: sink.images
    inputs:
      frame: camera.frame
      cloud: extrinsics.cloud
      heads: heads.heads
      objects: objects.objects
      visibility: visibility.visibility
      sides: sides.sides
      truth: camera.truth
      images: views.views
  json:
    plugin: sink.json
    inputs: { perception: perception.perception, metrics: evaluate.metrics, in: objects.metrics }
variants:
  markerless: {}
  true_heads:
    objects: { inputs: { heads: true_heads.heads } }
    visibility: { inputs: { heads: true_heads.heads } }
    sides: { inputs: { heads: true_heads.heads } }
    perception: { inputs: { heads: true_heads.heads } }
    views: { inputs: { heads: true_heads.heads } }
    evaluate: { inputs: { heads: true_heads.heads } }
    images: { inputs: { heads: true_heads.heads } }
  true_objects:
    visibility: { inputs: { objects: true_objects.objects } }
    sides: { inputs: { objects: true_objects.objects } }
    perception: { inputs: { objects: true_objects.objects } }
    evaluate: { inputs: { objects: true_objects.objects } }
    images: { inputs: { objects: true_objects.objects } }
  truth:
    objects: { inputs: { heads: true_heads.heads } }
    visibility: { inputs: { heads: true_heads.heads, objects: true_objects.objects } }
    sides: { inputs: { heads: true_heads.heads, objects: true_objects.objects } }
    perception: { inputs: { heads: true_heads.heads, objects: true_objects.objects } }
    views: { inputs: { heads: true_heads.heads } }
    evaluate: { inputs: { heads: true_heads.heads, objects: true_objects.objects } }
    images: { inputs: { heads: true_heads.heads, objects: true_objects.objects } }
  tracer_voxel:
    visibility: { plugin: occlusion.voxel_traversal, params: { leaf_m: 0.02, delta_m: 0.03, head_clearance_m: 0.08 } }
