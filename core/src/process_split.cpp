#include "perspecta/core/process_split.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace perspecta::core {

namespace {

std::string part_of(const NodeConfig& n) { return n.process.empty() ? kDefaultProcess : n.process; }

// A ROS 2 name segment: [A-Za-z0-9_], not starting with a digit.
std::string segment(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "p" + out;
  return out;
}

YAML::Node scalar(const std::string& s) { return YAML::Node(s); }

void add_bridge_params(NodeConfig& n, const BridgeOptions& o, const std::string& topic, const std::string& type) {
  n.params["topic"] = scalar(topic);
  n.params["type"] = scalar(type);
  n.params["qos"] = scalar("lossless");   // reliable, keep all: the split run equals the one-process run
  n.params["ticks"] = YAML::Node(true);
  n.params["domain"] = YAML::Node(o.domain);
  n.params["multicast"] = YAML::Node(o.multicast);
  if (!o.interface.empty()) n.params["interface"] = scalar(o.interface);
  if (!o.peers.empty()) {
    YAML::Node peers(YAML::NodeType::Sequence);
    for (const auto& p : o.peers) peers.push_back(p);
    n.params["peers"] = peers;
  }
}

}  // namespace

std::vector<std::string> process_names(const GraphConfig& cfg) {
  std::vector<std::string> out;
  for (const auto& n : cfg.nodes)
    if (std::find(out.begin(), out.end(), part_of(n)) == out.end()) out.push_back(part_of(n));
  return out;
}

GraphConfig split_for_process(const GraphConfig& cfg, const Graph& whole, const std::string& process,
                              const BridgeOptions& o, ProcessPlan* plan) {
  const std::vector<std::string> parts = process_names(cfg);
  const std::string file = cfg.file.empty() ? std::string("<config>") : cfg.file.string();
  if (std::find(parts.begin(), parts.end(), process) == parts.end()) {
    std::string list;
    for (const auto& p : parts) list += (list.empty() ? "" : ", ") + p;
    throw ConfigErrors({Diagnostic{file, 0, 0, "--process",
                                   "no node runs in process '" + process + "'; the config's processes: " + list}});
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < cfg.nodes.size(); ++k) index[cfg.nodes[k].name] = k;
  const std::string graph_name = segment(cfg.file.empty() ? std::string("graph") : cfg.file.stem().string());
  auto topic_of = [&](const InputRef& r) { return "/perspecta/" + graph_name + "/" + segment(r.node) + "/" + segment(r.output); };

  std::vector<Diagnostic> errors;
  // The type an upstream output port carries (from the validated graph's specs).
  auto type_of = [&](const InputRef& r) -> std::string {
    const auto& up = whole.nodes[index.at(r.node)];
    for (const auto& port : up.instance->spec().outputs())
      if (port.name == r.output) {
        if (port.type == "*")
          errors.push_back(Diagnostic{file, r.at.line, r.at.column, "nodes." + r.node,
                                      "the edge from " + r.node + "." + r.output +
                                          " crosses processes but its type is open ('*'); put both ends in one process"});
        return port.type;
      }
    return "*";
  };

  GraphConfig out = cfg;
  out.nodes.clear();
  ProcessPlan p;
  p.process = process;
  p.processes = parts;
  std::vector<NodeConfig> subscribers, members, publishers;
  std::set<std::string> subscribed;
  std::map<std::string, std::set<std::string>> consumers;   // upstream node.port -> other parts reading it
  std::map<std::string, InputRef> published;
  for (const auto& n : cfg.nodes) {
    const std::string part = part_of(n);
    for (const auto& r : n.inputs) {
      const std::string up_part = part_of(cfg.nodes[index.at(r.node)]);
      if (up_part == process && part != process) {
        consumers[r.node + "." + r.output].insert(part);
        published.emplace(r.node + "." + r.output, r);
      }
    }
    if (part != process) continue;
    NodeConfig m = n;
    for (auto& r : m.inputs) {
      const std::string up_part = part_of(cfg.nodes[index.at(r.node)]);
      if (up_part == process) continue;
      const std::string bridge = "dds_from_" + segment(r.node) + "_" + segment(r.output);
      if (subscribed.insert(bridge).second) {
        NodeConfig s;
        s.name = bridge;
        s.plugin = "dds.subscribe";
        s.at = r.at;
        s.plugin_at = r.at;
        s.process = process;
        add_bridge_params(s, o, topic_of(r), type_of(r));
        s.params["wait_for_publisher_s"] = YAML::Node(o.wait_s);
        subscribers.push_back(s);
        p.links.push_back(PeerLink{r.node + "." + r.output, topic_of(r), type_of(r), up_part, false});
      }
      r.node = bridge;
      r.output = "out";
    }
    members.push_back(std::move(m));
  }
  for (const auto& [edge, r] : published) {
    NodeConfig pub;
    pub.name = "dds_to_" + segment(r.node) + "_" + segment(r.output);
    pub.plugin = "dds.publish";
    pub.at = r.at;
    pub.plugin_at = r.at;
    pub.process = process;
    pub.inputs.push_back(InputRef{"in", r.node, r.output, r.at});
    add_bridge_params(pub, o, topic_of(r), type_of(r));
    pub.params["wait_for_subscribers"] = YAML::Node(int(consumers[edge].size()));
    pub.params["wait_for_subscribers_s"] = YAML::Node(o.wait_s);
    publishers.push_back(pub);
    for (const auto& other : consumers[edge]) p.links.push_back(PeerLink{edge, topic_of(r), type_of(r), other, true});
  }
  if (!errors.empty()) throw ConfigErrors(errors);
  // Bridges first and last; the part's own nodes keep their file order (metrics.jsonl's order).
  for (auto* group : {&subscribers, &members, &publishers})
    for (auto& n : *group) out.nodes.push_back(std::move(n));
  if (plan) *plan = p;
  return out;
}

void record_peers(const std::filesystem::path& run_json, const ProcessPlan& plan, const BridgeOptions& o) {
  nlohmann::json run;
  {
    std::ifstream in(run_json);
    if (!in) return;
    in >> run;
  }
  run["process"] = plan.process;
  run["processes"] = plan.processes;
  nlohmann::json peers = nlohmann::json::array();
  for (const auto& l : plan.links)
    peers.push_back({{"process", l.process},
                     {"direction", l.publishes ? "publishes" : "subscribes"},
                     {"edge", l.edge},
                     {"topic", l.topic},
                     {"type", l.type}});
  run["peers"] = peers;
  run["dds"] = {{"domain", o.domain}, {"interface", o.interface}, {"multicast", o.multicast}, {"peers", o.peers}};
  std::ofstream(run_json) << run.dump(2) << "\n";
}

}  // namespace perspecta::core
