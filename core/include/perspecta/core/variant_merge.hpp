// How a variant's patch changes the graph's `nodes:` (the rule is in docs/user_guide.md,
// "A/B runs"). The merge works on the YAML nodes themselves and keeps their marks, so
// every diagnostic about the merged graph points at the line where the key is written,
// in the base graph or in the variant.
#pragma once

#include <yaml-cpp/yaml.h>

namespace perspecta::core {

// The patch key that asks a plugin-swapping variant to keep merging the base's params.
inline constexpr const char* kParamsMergeKey = "params_merge";

// `nodes` with `patch` (node name -> {plugin, inputs, params, params_merge}) applied:
// - a patched node whose `plugin:` names a different kind takes the patch's `params`
//   only (the base's params, nested tables such as inner_params included, are dropped),
//   unless the patch says `params_merge: true`;
// - otherwise maps merge key by key, at every depth, and any other value is replaced;
// - a node only the patch names is added.
// Neither argument is modified; the result shares their nodes (and marks).
YAML::Node merge_variant_nodes(const YAML::Node& nodes, const YAML::Node& patch);

}  // namespace perspecta::core
