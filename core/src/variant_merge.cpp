#include "perspecta/core/variant_merge.hpp"

#include <map>
#include <string>
#include <utility>

namespace perspecta::core {

namespace {

using Entry = std::pair<YAML::Node, YAML::Node>;   // key node, value node

std::string key_of(const YAML::Node& k) { return k.IsScalar() ? k.Scalar() : std::string(); }

std::map<std::string, Entry> entries(const YAML::Node& map) {
  std::map<std::string, Entry> out;
  for (auto it = map.begin(); it != map.end(); ++it) out.emplace(key_of(it->first), Entry{it->first, it->second});
  return out;
}

// A new map: each entry of `base` (its value `combine(key, base value, patch value)`
// where the patch has the key; dropped where `keep(key)` is false and the patch lacks it),
// then the entries only the patch has (their value `added(patch value)`). Keys keep the
// node they were written as, and so their marks: the patch's when it has the key, unless
// `base_keys` (a patched graph node is placed where the base graph defines it).
template <class Combine, class Keep, class Added>
YAML::Node overlay(const YAML::Node& base, const YAML::Node& patch, Combine combine, Keep keep, Added added,
                   bool base_keys = false) {
  YAML::Node out(YAML::NodeType::Map);
  const auto extra = entries(patch);
  for (auto it = base.begin(); it != base.end(); ++it) {
    const std::string k = key_of(it->first);
    const auto p = extra.find(k);
    if (p != extra.end()) out.force_insert(base_keys ? it->first : p->second.first, combine(k, it->second, p->second.second));
    else if (keep(k)) out.force_insert(it->first, it->second);
  }
  const auto own = entries(base);
  for (auto it = patch.begin(); it != patch.end(); ++it)
    if (!own.count(key_of(it->first))) out.force_insert(it->first, added(it->second));
  return out;
}

const auto kKeepAll = [](const std::string&) { return true; };
const auto kAsWritten = [](const YAML::Node& n) { return n; };

// Maps merge key by key; anything else is replaced by the patch.
YAML::Node merged(const YAML::Node& base, const YAML::Node& patch) {
  if (!base.IsMap() || !patch.IsMap()) return patch;
  return overlay(
      base, patch, [](const std::string&, const YAML::Node& b, const YAML::Node& p) { return merged(b, p); }, kKeepAll,
      kAsWritten);
}

bool says_params_merge(const YAML::Node& patch) {
  const YAML::Node m = patch[kParamsMergeKey];
  bool b = false;
  return m && m.IsScalar() && YAML::convert<bool>::decode(m, b) && b;
}

bool swaps_plugin(const YAML::Node& base, const YAML::Node& patch) {
  const YAML::Node p = patch["plugin"];
  if (!p || !p.IsScalar()) return false;
  const YAML::Node b = base["plugin"];
  return !b || !b.IsScalar() || b.Scalar() != p.Scalar();
}

YAML::Node without_params_merge(const YAML::Node& patch) {
  if (!patch.IsMap() || !patch[kParamsMergeKey]) return patch;
  YAML::Node out(YAML::NodeType::Map);
  for (auto it = patch.begin(); it != patch.end(); ++it)
    if (key_of(it->first) != kParamsMergeKey) out.force_insert(it->first, it->second);
  return out;
}

YAML::Node patched_node(const YAML::Node& base, const YAML::Node& patch) {
  if (patch.IsNull()) return base;
  if (!base.IsMap() || !patch.IsMap()) return patch;
  const YAML::Node body = without_params_merge(patch);
  if (!swaps_plugin(base, patch) || says_params_merge(patch)) return merged(base, body);
  // A new plugin starts from its own defaults: the base's params do not apply to it.
  return overlay(
      base, body,
      [](const std::string& k, const YAML::Node& b, const YAML::Node& p) { return k == "params" ? p : merged(b, p); },
      [](const std::string& k) { return k != "params"; }, kAsWritten);
}

}  // namespace

YAML::Node merge_variant_nodes(const YAML::Node& nodes, const YAML::Node& patch) {
  if (!nodes.IsMap() || !patch.IsMap()) return nodes;
  return overlay(
      nodes, patch, [](const std::string&, const YAML::Node& b, const YAML::Node& p) { return patched_node(b, p); },
      kKeepAll, without_params_merge, true);
}

}  // namespace perspecta::core
