#include "perspecta/core/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "perspecta/messages/metrics.hpp"
#include "perspecta/version.hpp"

#ifndef PERSPECTA_SOURCE_DIR
#define PERSPECTA_SOURCE_DIR ""
#endif

namespace perspecta::core {

namespace fs = std::filesystem;
using nlohmann::json;
// Names, messages and parameters can hold bytes that are not UTF-8 (a file name, a data
// file's text): they are written as U+FFFD rather than failing the whole file.
constexpr auto kReplaceInvalidUtf8 = nlohmann::json::error_handler_t::replace;

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string hex(std::uint64_t v) {
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << v;
  return os.str();
}

std::string git_revision() {
  const std::string dir = PERSPECTA_SOURCE_DIR;
  if (dir.empty()) return "unknown";
  const std::string cmd = "git -C '" + dir + "' rev-parse HEAD 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  char buf[128] = {0};
  std::string out;
  if (fgets(buf, sizeof buf, p)) out = buf;
  pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

json summary(const std::vector<double>& s) {
  if (s.empty()) return json{{"count", 0}};
  std::vector<double> v = s;
  std::sort(v.begin(), v.end());
  auto q = [&](double p) {
    const double idx = p * double(v.size() - 1);
    const std::size_t lo = std::size_t(std::floor(idx)), hi = std::size_t(std::ceil(idx));
    return v[lo] + (v[hi] - v[lo]) * (idx - double(lo));
  };
  double mean = 0;
  for (double x : v) mean += x;
  mean /= double(v.size());
  return json{{"count", v.size()},       {"mean_ms", mean * 1e3}, {"p50_ms", q(0.5) * 1e3},
              {"p95_ms", q(0.95) * 1e3}, {"max_ms", v.back() * 1e3}};
}

// Lets nodes create nested nodes from the run's plugin registry.
class RegistryHost : public NodeHost {
 public:
  RegistryHost(Graph& g, std::uint64_t seed, fs::path dir) : g_(g), seed_(seed), dir_(std::move(dir)) {}
  std::unique_ptr<EmbeddedNode> create_node(const std::string& kind, const ParamTable& params,
                                            const std::string& name) override {
    if (!g_.registry) throw RuntimeFailure("no plugin registry for nested node '" + name + "'");
    auto inst = g_.registry->create(kind, name);
    const RegistryPlugins plugins(*g_.registry);
    bind_table(*inst, kind, params, name, &plugins);
    inst->context().configure(name, splitmix64(seed_ ^ std::hash<std::string>{}(name)), dir_, this);
    inst->open();
    return inst;
  }

 private:
  Graph& g_;
  std::uint64_t seed_;
  fs::path dir_;
};

}  // namespace

Executor::Executor(Graph& graph, RunOptions options) : g_(graph), opt_(std::move(options)) {
  const std::size_t N = g_.nodes.size();
  std::vector<std::size_t> level(N, 0);
  for (std::size_t k : g_.order)
    for (const auto& e : g_.nodes[k].inputs) level[k] = std::max(level[k], level[e.from_node] + 1);
  std::size_t max_level = 0;
  for (std::size_t k = 0; k < N; ++k) max_level = std::max(max_level, level[k]);
  levels_.assign(N ? max_level + 1 : 0, {});
  for (std::size_t k : g_.order) levels_[level[k]].push_back(k);
  samples_.assign(N, {});
  ended_.assign(N, false);
  errors_.assign(N, {});
  error_kind_.assign(N, 0);
  active_.assign(N, true);
  if (opt_.sources_only)
    for (std::size_t k = 0; k < N; ++k) active_[k] = g_.nodes[k].source;
}

void Executor::run_node(std::size_t k, std::int64_t tick, bool finishing) {
  auto& node = g_.nodes[k];
  if (!active_[k] || !node.instance) return;
  Context& ctx = node.instance->context();
  ctx.begin_tick(tick, finishing);
  ctx.clear_outputs();
  try {
    if (node.source && opt_.replay) {
      // Replayed sources: the recorded messages, not the node.
      if (!finishing && std::size_t(tick) < opt_.replay->size()) {
        const auto& rec = (*opt_.replay)[std::size_t(tick)];
        auto it = rec.outputs.find(node.name);
        if (it != rec.outputs.end())
          for (std::size_t s = 0; s < it->second.size() && s < ctx.outputs().size(); ++s)
            ctx.outputs()[s].message = it->second[s];
      }
      if (std::size_t(tick) >= opt_.replay->size()) ended_[k] = true;
      return;
    }
    for (auto& in : ctx.inputs()) in.message.reset();
    bool any = false;
    for (const auto& e : node.inputs) {
      MessagePtr m = g_.nodes[e.from_node].instance->context().outputs()[e.from_slot].message;
      ctx.inputs()[e.to_slot].message = m;
      any = any || m;
    }
    bool ready = true;
    const auto& ins = node.instance->spec().inputs();
    for (std::size_t s = 0; s < ins.size(); ++s)
      if (ins[s].required && !ctx.inputs()[s].message) ready = false;
    const auto t0 = std::chrono::steady_clock::now();
    if (finishing) {
      // Only a process() call in the finish tick counts as a timing sample.
      if (any && ready) {
        node.instance->node().process(ctx);
        samples_[k].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      node.instance->finish();
      return;
    } else if (node.source) {
      if (ended_[k]) return;
      node.instance->node().process(ctx);
      if (ctx.stream_ended()) {
        ended_[k] = true;
        ctx.clear_outputs();
      }
    } else if (any && ready) {
      node.instance->node().process(ctx);
    } else {
      return;
    }
    samples_[k].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } catch (const InvalidInput& e) {
    errors_[k] = e.what();
    error_kind_[k] = 1;
  } catch (const std::exception& e) {
    errors_[k] = e.what();
    error_kind_[k] = 2;
  } catch (...) {
    errors_[k] = "unknown exception";
    error_kind_[k] = 2;
  }
}

void Executor::run_tick(std::int64_t tick, bool finishing, RunResult& r) {
  for (const auto& level : levels_) {
    if (opt_.parallel && level.size() > 1) {
      tbb::parallel_for(std::size_t(0), level.size(), [&](std::size_t i) { run_node(level[i], tick, finishing); });
    } else {
      for (std::size_t k : level) run_node(k, tick, finishing);
    }
    for (std::size_t k : level)
      if (error_kind_[k] && r.ok) {
        r.ok = false;
        r.failed_node = g_.nodes[k].name;
        r.error = errors_[k];
        r.invalid_input = error_kind_[k] == 1;
      }
    if (!r.ok) return;
  }
  // Metrics and source hashes of this tick, in node order (deterministic).
  for (std::size_t k = 0; k < g_.nodes.size(); ++k) {
    auto& node = g_.nodes[k];
    if (!node.instance || !active_[k]) continue;
    const auto& outs = node.instance->context().outputs();
    for (std::size_t s = 0; s < outs.size(); ++s) {
      const MessagePtr& m = outs[s].message;
      if (!m) continue;
      if (node.source && opt_.hash_inputs)
        inputs_text_ += json{{"tick", tick}, {"port", node.name + "." + outs[s].name}, {"hash", hex(m->content_hash())}}
                            .dump(-1, ' ', false, kReplaceInvalidUtf8) +
                        "\n";
      if (m->type_name() == Metrics::kType) {
        const auto& metrics = static_cast<const Metrics&>(*m);
        for (const auto& [name, v] : metrics.values) {
          json line{{"tick", tick}, {"node", node.name}, {"metric", name}};
          line["value"] = std::isfinite(v) ? json(v) : json(nullptr);
          if (finishing) line["final"] = true;
          metrics_text_ += line.dump(-1, ' ', false, kReplaceInvalidUtf8) + "\n";
        }
      }
    }
  }
  if (opt_.record && !finishing) {
    RecordedTick rec;
    for (std::size_t k = 0; k < g_.nodes.size(); ++k) {
      auto& node = g_.nodes[k];
      if (!node.source || !node.instance) continue;
      std::vector<MessagePtr> slots;
      for (const auto& s : node.instance->context().outputs()) slots.push_back(s.message);
      rec.outputs[node.name] = std::move(slots);
    }
    opt_.record->push_back(std::move(rec));
  }
}

RunResult Executor::run() {
  RunResult r;
  r.out_dir = opt_.out_dir;
  std::error_code ec;
  fs::create_directories(opt_.out_dir, ec);
  if (ec) {
    r.ok = false;
    r.invalid_input = true;
    r.error = "cannot create run directory " + opt_.out_dir.string() + ": " + ec.message();
    return r;
  }
  std::ofstream metrics_file(opt_.out_dir / "metrics.jsonl", std::ios::binary);
  std::ofstream inputs_file(opt_.out_dir / "inputs.jsonl", std::ios::binary);
  auto flush_jsonl = [&] {
    metrics_file << metrics_text_;
    inputs_file << inputs_text_;
    metrics_file.flush();
    inputs_file.flush();
    metrics_text_.clear();
    inputs_text_.clear();
  };

  std::unique_ptr<tbb::global_control> threads;
  if (opt_.threads > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    std::size_t(opt_.threads));
  RegistryHost host(g_, opt_.seed, opt_.out_dir);
  for (std::size_t k : g_.order) {
    auto& node = g_.nodes[k];
    if (!node.instance || !active_[k]) continue;
    node.instance->context().configure(node.name, splitmix64(opt_.seed ^ std::hash<std::string>{}(node.name)),
                                       opt_.out_dir, &host);
  }
  // Open in topological order; a failure stops before any tick.
  for (std::size_t k : g_.order) {
    auto& node = g_.nodes[k];
    if (!node.instance || !active_[k] || (node.source && opt_.replay)) continue;
    try {
      node.instance->open();
    } catch (const InvalidInput& e) {
      r.ok = false;
      r.invalid_input = true;
      r.failed_node = node.name;
      r.error = std::string("open: ") + e.what();
      break;
    } catch (const std::exception& e) {
      r.ok = false;
      r.failed_node = node.name;
      r.error = std::string("open: ") + e.what();
      break;
    }
  }
  const bool tty = opt_.progress;
  if (r.ok) {
    const auto loop_start = std::chrono::steady_clock::now();
    std::int64_t tick = 0;
    for (;; ++tick) {
      if (opt_.frames && tick >= *opt_.frames) break;
      run_tick(tick, false, r);
      if (!r.ok) break;
      bool all_ended = true, any_source = false;
      for (std::size_t k = 0; k < g_.nodes.size(); ++k)
        if (g_.nodes[k].source && active_[k]) {
          any_source = true;
          all_ended = all_ended && ended_[k];
        }
      flush_jsonl();
      if (!any_source || all_ended) {
        // The tick on which the last source ended carried no frame: not part of the recording.
        if (opt_.record && !opt_.record->empty()) opt_.record->pop_back();
        break;
      }
      r.ticks = tick + 1;
      if (tty) std::cerr << "\r[perspecta] tick " << r.ticks << std::flush;
    }
    if (tty) std::cerr << "\r[perspecta] " << r.ticks << " ticks done          \n" << std::flush;
    if (r.ok && !opt_.sources_only) run_tick(r.ticks, true, r);
    flush_jsonl();
    r.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  }
  // Close every opened node, even after a failure.
  for (std::size_t k : g_.order) {
    auto& node = g_.nodes[k];
    if (!node.instance) continue;
    try {
      node.instance->close();
    } catch (const std::exception& e) {
      if (r.ok) {
        r.ok = false;
        r.failed_node = node.name;
        r.error = std::string("close: ") + e.what();
      }
    }
  }
  for (std::size_t k = 0; k < g_.nodes.size(); ++k) r.timing.push_back({g_.nodes[k].name, samples_[k]});
  write_run_files(r);
  return r;
}

void Executor::write_run_files(const RunResult& r) {
  json nodes = json::array();
  json timing = json::object();
  json samples = json::object();
  for (std::size_t k = 0; k < g_.nodes.size(); ++k) {
    const auto& n = g_.nodes[k];
    json params = json::object();
    if (n.instance)
      for (const auto& [key, v] : n.instance->resolved()) params[key] = ParamSpec::format(v);
    nodes.push_back(json{{"name", n.name},
                         {"plugin", n.plugin.kind},
                         {"version", n.plugin.version},
                         {"role", n.plugin.role},
                         {"build_id", n.plugin.build_id},
                         {"library", n.plugin.library.string()},
                         {"params", params}});
    timing[n.name] = summary(samples_[k]);
    samples[n.name] = json{{"samples_s", samples_[k]}};
  }
  // Which output feeds which input, as wired by the config.
  json edges = json::array();
  for (const auto& n : g_.nodes)
    for (const auto& e : n.inputs) {
      const auto& up = g_.nodes[e.from_node];
      if (!up.instance || !n.instance) continue;
      edges.push_back(json{{"from", up.name + "." + up.instance->spec().outputs()[e.from_slot].name},
                           {"to", n.name + "." + n.instance->spec().inputs()[e.to_slot].name}});
    }
  Hasher h;
  h.add(g_.config_text.data(), g_.config_text.size());
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  json run{{"perspecta", PERSPECTA_SDK_VERSION},
           {"sdk_abi", PERSPECTA_SDK_ABI_VERSION},
           {"config", g_.file.string()},
           {"config_hash", hex(h.digest())},
           {"variant", opt_.variant},
           {"argv", opt_.argv},
           {"seed", opt_.seed},
           {"frames_limit", opt_.frames ? json(*opt_.frames) : json(nullptr)},
           {"ticks", r.ticks},
           {"executor", opt_.parallel ? "parallel" : "serial"},
           {"status", r.ok ? "ok" : "failed"},
           {"git_revision", git_revision()},
           {"finished_utc", stamp},
           {"nodes", nodes},
           {"edges", edges},
           {"timing", timing}};
  if (!r.ok) run["error"] = json{{"node", r.failed_node}, {"message", r.error}};
  // Dumped before the file is opened, and never throwing: run.json is never left empty.
  const std::string run_text = run.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n";
  const std::string timing_text = json{{"nodes", samples}}.dump(-1, ' ', false, kReplaceInvalidUtf8) + "\n";
  std::ofstream(opt_.out_dir / "run.json", std::ios::binary) << run_text;
  std::ofstream(opt_.out_dir / "timing.json", std::ios::binary) << timing_text;
}

}  // namespace perspecta::core
