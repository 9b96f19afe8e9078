# expect: :8:13: nodes.add.plugin: unknown plugin 'test.ad' (did you mean 'test.add'?); nearest installed: test.add
# expect: add a folder with --plugin-path or the config's plugin_path
perspecta: 1
nodes:
  count:
    plugin: test.counter
  add:
    plugin: test.ad
    inputs: { a: count.value }
