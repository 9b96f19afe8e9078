# Watch a graph live in Foxglove (issue 18, docs/foxglove.md "Live view"): the demo scene
# (two people, six objects, a cereal box) with heads and objects from the scene's truth,
# Algorithm 1's lines of sight and P, served by sink.foxglove on ws://<this machine>:8765.
#
#   perspecta run configs/live_view.yaml
#
# Then in Foxglove: Open connection -> Foxglove WebSocket -> ws://localhost:8765, and load
# configs/foxglove_layout.json (Layouts -> Import from file). `wait_for` holds the first tick
# until a client has subscribed to the colour image (at most wait_timeout_s), so a short run
# is not over before Foxglove is connected; remove it to run without waiting.
perspecta: 1
description: the demo scene served live over the Foxglove WebSocket protocol (truth heads and objects, voxel lines of sight, P)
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
  sides:
    plugin: spatial.left_right
    inputs: { heads: heads.heads, objects: objects.objects }
  perception:
    plugin: perspective.matrix
    inputs: { heads: heads.heads, objects: objects.objects, visibility: visibility.visibility, sides: sides.sides }
  live:
    plugin: sink.foxglove
    inputs:
      frame: camera.frame
      cloud: camera.cloud
      heads: heads.heads
      objects: objects.objects
      visibility: visibility.visibility
      perception: perception.perception
    params: { port: 8765, queue: 8, wait_for: [/camera/rgb], wait_timeout_s: 60 }
