#include "perspecta/ab/run_directory.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "perspecta/ab/common.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::ab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw InvalidInput(where + ": " + what); }

std::string type_of(const json& v) { return v.type_name(); }

const json& require(const json& obj, const char* key, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end()) fail(where, std::string("missing key '") + key + "'");
  return *it;
}

std::int64_t require_tick(const json& obj, const std::string& where) {
  const json& t = require(obj, "tick", where);
  if (!t.is_number_integer()) fail(where, "'tick' must be an integer, got " + t.dump());
  const auto v = t.get<std::int64_t>();
  if (v < 0) fail(where, "'tick' must be >= 0, got " + std::to_string(v));
  return v;
}

std::string require_string(const json& obj, const char* key, const std::string& where, bool allow_empty = false) {
  const json& s = require(obj, key, where);
  if (!s.is_string()) fail(where, std::string("'") + key + "' must be a string, got " + type_of(s) + " " + s.dump());
  auto v = s.get<std::string>();
  if (v.empty() && !allow_empty) fail(where, std::string("'") + key + "' must not be empty");
  return v;
}

double number_of(const json& v, const std::string& where, const std::string& key) {
  if (!v.is_number()) fail(where, "'" + key + "' must be a number, got " + type_of(v) + " " + v.dump());
  return v.get<double>();
}

// Calls f(line_object, "path:line") for every non-blank line.
template <class F>
void for_each_jsonl(const fs::path& path, F&& f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("cannot read '" + path.string() + "'");
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    json obj;
    try {
      obj = json::parse(line);
    } catch (const json::parse_error& e) {
      fail(where, std::string("not valid JSON (truncated or corrupt line?): ") + e.what());
    }
    if (!obj.is_object()) fail(where, "expected a JSON object, got " + type_of(obj));
    f(obj, where);
  }
  if (in.bad()) throw InvalidInput("error while reading '" + path.string() + "'");
}

void load_metrics(const fs::path& path, const std::string& variant, RunMetrics& into) {
  for_each_jsonl(path, [&](const json& obj, const std::string& where) {
    const std::int64_t tick = require_tick(obj, where);
    const std::string node = require_string(obj, "node", where, true);
    const std::string metric = require_string(obj, "metric", where);
    const json& v = require(obj, "value", where);
    double value = kNaN;
    if (!v.is_null()) value = number_of(v, where, "value");
    bool final_value = false;
    if (const auto it = obj.find("final"); it != obj.end()) {
      if (!it->is_boolean()) fail(where, "'final' must be true or false, got " + it->dump());
      final_value = it->get<bool>();
    }
    const std::string name = node.empty() ? metric : node + "." + metric;
    if (const auto it = obj.find("unit"); it != obj.end() && !it->is_null()) {
      if (!it->is_string()) fail(where, "'unit' must be a string, got " + it->dump());
      const auto unit = it->get<std::string>();
      auto [u, inserted] = into.units.emplace(name, unit);
      if (!inserted && u->second != unit) {
        fail(where, "metric '" + name + "' has unit '" + unit + "' but was recorded in '" + u->second + "' before");
      }
    }
    try {
      if (final_value) {
        into.add_final_metric(variant, name, value);
      } else {
        into.add_metric(variant, name, tick, value);
      }
    } catch (const InvalidInput& e) {
      fail(where, e.what());
    }
  });
}

void load_inputs(const fs::path& path, const std::string& variant, RunMetrics& into) {
  for_each_jsonl(path, [&](const json& obj, const std::string& where) {
    const std::int64_t tick = require_tick(obj, where);
    const std::string port = require_string(obj, "port", where);
    const std::string hex = require_string(obj, "hash", where);
    try {
      into.add_input_hash(variant, tick, port, parse_hash_hex(hex, where));
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      if (what.rfind(where, 0) == 0) throw;
      fail(where, what);
    }
  });
}

void load_timing(const fs::path& path, const std::string& variant, RunMetrics& into) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("cannot read '" + path.string() + "'");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    fail(path.string(), std::string("not valid JSON (truncated or corrupt?): ") + e.what());
  }
  const std::string where = path.string();
  if (!doc.is_object()) fail(where, "expected an object {\"nodes\": {...}}, got " + type_of(doc));
  const json& nodes = require(doc, "nodes", where);
  if (!nodes.is_object()) fail(where, "'nodes' must be an object of node name -> timing, got " + type_of(nodes));
  auto& data = into.variant(variant);
  for (const auto& [name, t] : nodes.items()) {
    const std::string at = where + ": nodes." + name;
    if (!t.is_object()) fail(at, "expected {\"samples_s\": [...]} or a summary object, got " + type_of(t));
    NodeLatency latency;
    if (const auto s = t.find("samples_s"); s != t.end()) {
      if (!s->is_array()) fail(at, "'samples_s' must be an array of seconds, got " + type_of(*s));
      for (std::size_t i = 0; i < s->size(); ++i) {
        const double v = number_of((*s)[i], at, "samples_s[" + std::to_string(i) + "]");
        if (!(v >= 0.0) || !std::isfinite(v)) {
          fail(at, "samples_s[" + std::to_string(i) + "] = " + (*s)[i].dump() + " is not a duration >= 0");
        }
        latency.samples_s.push_back(v);
      }
    }
    if (latency.samples_s.empty() && t.contains("count")) {
      LatencySummary sum;
      const json& count = require(t, "count", at);
      if (!count.is_number_unsigned() && !(count.is_number_integer() && count.get<std::int64_t>() >= 0)) {
        fail(at, "'count' must be an integer >= 0, got " + count.dump());
      }
      sum.count = count.get<std::size_t>();
      sum.mean_s = number_of(require(t, "mean_s", at), at, "mean_s");
      sum.p50_s = number_of(require(t, "p50_s", at), at, "p50_s");
      sum.p95_s = number_of(require(t, "p95_s", at), at, "p95_s");
      sum.max_s = number_of(require(t, "max_s", at), at, "max_s");
      latency.summary = sum;
    } else if (!t.contains("samples_s")) {
      fail(at, "expected 'samples_s' or a summary with 'count', 'mean_s', 'p50_s', 'p95_s', 'max_s'");
    }
    data.latency[name] = std::move(latency);
  }
}

void load_run_json(const fs::path& path, const std::string& variant, RunMetrics& into) {
  std::ifstream in(path, std::ios::binary);
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    into.notes.push_back("variant '" + variant + "': " + path.string() + " is not valid JSON; provenance not read");
    return;
  }
  if (!doc.is_object()) return;
  if (const auto s = doc.find("status"); s != doc.end() && s->is_string() && s->get<std::string>() != "ok") {
    std::string note = "variant '" + variant + "': the run's status is '" + s->get<std::string>() + "'";
    if (const auto e = doc.find("error"); e != doc.end() && e->is_object()) {
      note += " (node " + e->value("node", std::string("?")) + ": " + e->value("message", std::string("")) + ")";
    }
    into.notes.push_back(note + "; its metrics may be incomplete");
  }
}

std::string folder_name(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  std::string name = p.filename().string();
  return name.empty() || name == "." ? "run" : name;
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

std::uint64_t parse_hash_hex(const std::string& text, const std::string& where) {
  std::string digits = text;
  if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) digits = digits.substr(2);
  if (digits.empty() || digits.size() > 16) {
    fail(where, "'hash' must be 1 to 16 hex digits, got \"" + text + "\"");
  }
  std::uint64_t v = 0;
  for (char ch : digits) {
    int d;
    if (ch >= '0' && ch <= '9') {
      d = ch - '0';
    } else if (ch >= 'a' && ch <= 'f') {
      d = ch - 'a' + 10;
    } else if (ch >= 'A' && ch <= 'F') {
      d = ch - 'A' + 10;
    } else {
      fail(where, "'hash' must be hex digits, got \"" + text + "\"");
    }
    v = (v << 4) | static_cast<std::uint64_t>(d);
  }
  return v;
}

void load_run_directory(const std::string& dir, const std::string& variant, RunMetrics& into) {
  const fs::path root(dir);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw InvalidInput("run directory '" + dir + "' does not exist or is not a folder");
  }
  const fs::path metrics = root / kMetricsFile, timing = root / kTimingFile, inputs = root / kInputsFile;
  const bool has_metrics = fs::is_regular_file(metrics, ec);
  const bool has_timing = fs::is_regular_file(timing, ec);
  const bool has_inputs = fs::is_regular_file(inputs, ec);
  if (!has_metrics && !has_timing && !has_inputs) {
    throw InvalidInput("'" + dir + "' holds none of " + kMetricsFile + ", " + kTimingFile + ", " + kInputsFile +
                       "; expected a perspecta run directory");
  }
  into.variant(variant);
  const std::string who = "variant '" + variant + "' (" + dir + ")";
  if (has_metrics) {
    load_metrics(metrics, variant, into);
  } else {
    into.notes.push_back(who + ": no " + std::string(kMetricsFile) + ", no per-frame metrics");
  }
  if (has_timing) {
    load_timing(timing, variant, into);
  } else {
    into.notes.push_back(who + ": no " + std::string(kTimingFile) + ", no latency");
  }
  if (has_inputs) {
    load_inputs(inputs, variant, into);
  } else {
    into.notes.push_back(who + ": no " + std::string(kInputsFile) + ", identical input cannot be checked");
  }
  if (fs::is_regular_file(root / kRunFile, ec)) load_run_json(root / kRunFile, variant, into);
}

RunMetrics load_run_directories(const std::vector<std::pair<std::string, std::string>>& variant_dirs) {
  RunMetrics runs;
  std::set<std::string> seen;
  for (const auto& [name, dir] : variant_dirs) {
    if (name.empty()) throw InvalidInput("run directory '" + dir + "': empty variant name");
    if (!seen.insert(name).second) {
      throw InvalidInput("variant name '" + name + "' is given twice (second for '" + dir + "')");
    }
    load_run_directory(dir, name, runs);
  }
  return runs;
}

RunMetrics load_compare(const std::string& run_a, const std::string& run_b) {
  std::string a = folder_name(run_a), b = folder_name(run_b);
  if (a == b) {
    a = "A-" + a;
    b = "B-" + b;
  }
  return load_run_directories({{a, run_a}, {b, run_b}});
}

RunFilesWriter::RunFilesWriter(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InvalidInput("cannot create run directory '" + dir + "': " + ec.message());
  metrics_.open(fs::path(dir) / kMetricsFile, std::ios::binary | std::ios::trunc);
  inputs_.open(fs::path(dir) / kInputsFile, std::ios::binary | std::ios::trunc);
  if (!metrics_ || !inputs_) throw InvalidInput("cannot open the run files in '" + dir + "' for writing");
}

void RunFilesWriter::metric(std::int64_t tick, const std::string& node, const std::string& metric, double value,
                            bool final_value, const std::string& unit) {
  json line{{"tick", tick}, {"node", node}, {"metric", metric}, {"value", number_or_null(value)}};
  if (final_value) line["final"] = true;
  if (!unit.empty()) line["unit"] = unit;
  metrics_ << line.dump() << '\n';
}

void RunFilesWriter::input_hash(std::int64_t tick, const std::string& port, std::uint64_t hash) {
  inputs_ << json{{"tick", tick}, {"port", port}, {"hash", hash_to_hex(hash)}}.dump() << '\n';
}

void RunFilesWriter::timing(const std::map<std::string, std::vector<double>>& samples_s) {
  std::map<std::string, NodeLatency> nodes;
  for (const auto& [name, s] : samples_s) nodes[name].samples_s = s;
  timing(nodes);
}

void RunFilesWriter::timing(const std::map<std::string, NodeLatency>& latency) {
  json nodes = json::object();
  for (const auto& [name, l] : latency) {
    if (!l.samples_s.empty() || !l.summary) {
      nodes[name] = {{"samples_s", l.samples_s}};
    } else {
      nodes[name] = {{"count", l.summary->count}, {"mean_s", l.summary->mean_s}, {"p50_s", l.summary->p50_s},
                     {"p95_s", l.summary->p95_s}, {"max_s", l.summary->max_s}};
    }
  }
  const fs::path path = fs::path(dir_) / kTimingFile;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << json{{"nodes", nodes}}.dump() << '\n';
  if (!out.flush()) throw InvalidInput("cannot write '" + path.string() + "'");
}

void RunFilesWriter::flush() {
  metrics_.flush();
  inputs_.flush();
  if (!metrics_ || !inputs_) throw InvalidInput("error while writing the run files in '" + dir_ + "'");
}

void write_run_directory(const RunMetrics& runs, const std::string& variant, const std::string& dir) {
  const VariantData& v = runs.variant(variant);
  RunFilesWriter w(dir);
  auto split = [](const std::string& name) -> std::pair<std::string, std::string> {
    const auto dot = name.find('.');
    if (dot == std::string::npos) return {"", name};
    return {name.substr(0, dot), name.substr(dot + 1)};
  };
  // Tick-major order, as the executor writes them.
  std::map<std::int64_t, std::vector<std::pair<std::string, double>>> by_tick;
  for (const auto& [name, series] : v.metrics) {
    for (const auto& [frame, value] : series) by_tick[frame].emplace_back(name, value);
  }
  for (const auto& [tick, values] : by_tick) {
    for (const auto& [name, value] : values) {
      const auto [node, metric] = split(name);
      const auto u = runs.units.find(name);
      w.metric(tick, node, metric, value, false, u == runs.units.end() ? "" : u->second);
    }
  }
  const std::int64_t end_tick = by_tick.empty() ? 0 : by_tick.rbegin()->first + 1;
  for (const auto& [name, value] : v.final_metrics) {
    const auto [node, metric] = split(name);
    const auto u = runs.units.find(name);
    w.metric(end_tick, node, metric, value, true, u == runs.units.end() ? "" : u->second);
  }
  for (const auto& [tick, hashes] : v.input_hashes) {
    for (const auto& [port, hash] : hashes) w.input_hash(tick, port, hash);
  }
  w.timing(v.latency);
  w.flush();
}

void write_sweep_index(const std::string& ab_dir, const SweepIndex& index) {
  json runs = json::array();
  for (const SweepRun& r : index.runs) runs.push_back({{"name", r.name}, {"value", r.value}, {"folder", r.folder}});
  const json doc = {{"format", "perspecta.ab_sweep"}, {"version", 1}, {"node", index.node}, {"param", index.param},
                    {"runs", runs}};
  const fs::path path = fs::path(ab_dir) / kSweepFile;
  std::ofstream out(path, std::ios::binary);
  out << doc.dump(2) << "\n";
  out.flush();
  if (!out) throw InvalidInput("cannot write '" + path.string() + "'");
}

bool has_sweep_index(const std::string& ab_dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(ab_dir) / kSweepFile, ec);
}

SweepIndex read_sweep_index(const std::string& ab_dir) {
  const fs::path path = fs::path(ab_dir) / kSweepFile;
  const std::string where = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(where, "cannot be read (an ab run over a sweep of a source parameter writes it)");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    fail(where, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail(where, "expected a JSON object, got " + type_of(doc));
  if (require_string(doc, "format", where) != "perspecta.ab_sweep")
    fail(where, "'format' must be \"perspecta.ab_sweep\", got " + doc["format"].dump());
  const json& version = require(doc, "version", where);
  if (!version.is_number_integer() || version.get<std::int64_t>() != 1)
    fail(where, "'version' must be 1 (this perspecta reads version 1), got " + version.dump());
  SweepIndex index;
  index.node = require_string(doc, "node", where);
  index.param = require_string(doc, "param", where);
  const json& runs = require(doc, "runs", where);
  if (!runs.is_array() || runs.empty()) fail(where, "'runs' must be a non-empty array, got " + runs.dump());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string at = where + ": runs[" + std::to_string(i) + "]";
    if (!runs[i].is_object()) fail(at, "expected an object, got " + type_of(runs[i]));
    SweepRun r{require_string(runs[i], "name", at), require_string(runs[i], "value", at, true),
               require_string(runs[i], "folder", at)};
    std::error_code ec;
    if (!fs::is_directory(fs::path(ab_dir) / r.folder, ec))
      fail(at, "'folder' " + r.folder + " is not a folder under " + ab_dir);
    index.runs.push_back(std::move(r));
  }
  return index;
}

}  // namespace perspecta::ab
