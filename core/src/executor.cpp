#include "perspecta/core/executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <time.h>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "perspecta/heap.hpp"
#include "perspecta/host/context_access.hpp"
#include "perspecta/host/tick.hpp"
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

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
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

// The nodes allocate and free frame-sized buffers every tick (a 640x480 cloud is 3.7 MB, its
// copies, images, z-buffers). glibc serves blocks above its mmap threshold (128 KiB at first)
// with fresh mappings and returns freed memory at the top of a heap to the kernel, so every
// tick faulted those pages in again and the kernel zeroed them: a tenth of the markerless
// graph's CPU (perf, 2026-12-22). A run keeps them instead: blocks below 32 MiB from the heap,
// up to 512 MiB of freed memory in the process (perspecta/heap.hpp: never lowered by a plugin
// asking for less).
void keep_freed_buffers() { (void)keep_freed_memory(512); }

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
    inst->configure(splitmix64(seed_ ^ std::hash<std::string>{}(name)), dir_, this);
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
  rank_.assign(N, 0);
  std::size_t r = 0;
  for (const auto& l : levels_)
    for (std::size_t k : l) rank_[k] = r++;
  successors_.assign(N, {});
  in_edges_.assign(N, 0);
  for (std::size_t k = 0; k < N; ++k)
    for (const auto& e : g_.nodes[k].inputs) {
      successors_[e.from_node].push_back(k);
      ++in_edges_[k];
    }
  samples_.assign(N, {});
  cpu_samples_.assign(N, {});
  ended_.assign(N, 0);
  errors_.assign(N, {});
  error_kind_.assign(N, 0);
  active_.assign(N, true);
  schedule_ = CriticalPathSchedule(successors_, g_.order);
  last_wall_s_.assign(N, 0.0);
  last_thread_cpu_s_.assign(N, 0.0);
  last_process_cpu_s_.assign(N, 0.0);
  sampled_.assign(N, 0);
  if (opt_.sources_only)
    for (std::size_t k = 0; k < N; ++k) active_[k] = g_.nodes[k].source;
}

// One node's tick goes through the SDK's tick driver (perspecta/host/tick.hpp), the same
// code the test harness and nested nodes run: it decides whether the node runs, times it,
// ends a source's stream and catches its failure. Here: the inputs from the upstream outputs,
// the driver's verdict into the run's records.
void Executor::run_node(std::size_t k, std::int64_t tick, bool finishing) {
  auto& node = g_.nodes[k];
  sampled_[k] = 0;
  if (!active_[k] || !node.instance) return;
  if (node.source && opt_.replay) {
    // Replayed sources: the recorded messages, not the node.
    Context& ctx = node.instance->context();
    host::ContextAccess::begin_tick(ctx, tick, finishing);
    host::ContextAccess::clear_outputs(ctx);
    if (!finishing && std::size_t(tick) < opt_.replay->size()) {
      const auto& rec = (*opt_.replay)[std::size_t(tick)];
      auto it = rec.outputs.find(node.name);
      auto& outs = host::ContextAccess::outputs(ctx);
      if (it != rec.outputs.end())
        for (std::size_t s = 0; s < it->second.size() && s < outs.size(); ++s) outs[s].message = it->second[s];
    }
    if (std::size_t(tick) >= opt_.replay->size()) ended_[k] = true;
    return;
  }
  for (const auto& e : node.inputs)
    node.instance->set_input_slot(e.to_slot, g_.nodes[e.from_node].instance->outputs()[e.from_slot].message);
  const host::TickResult r = host::run_tick(*node.instance, {tick, finishing, node.source});
  if (r.ended) ended_[k] = true;
  if (r.ran) {
    last_wall_s_[k] = r.wall_s;
    last_thread_cpu_s_[k] = r.thread_cpu_s;
    last_process_cpu_s_[k] = r.process_cpu_s;
    sampled_[k] = 1;
    samples_[k].push_back(r.wall_s);
    cpu_samples_[k].push_back(r.thread_cpu_s);
  }
  if (!r.ok()) {
    errors_[k] = r.error;
    error_kind_[k] = r.failure == host::TickResult::Failure::invalid_input ? 1 : 2;
  }
}

CriticalPathSchedule::CriticalPathSchedule(std::vector<std::vector<std::size_t>> successors,
                                           std::vector<std::size_t> order)
    : successors_(std::move(successors)), order_(std::move(order)) {
  cost_s_.assign(successors_.size(), 0.0);
  extra_threads_.assign(successors_.size(), -1.0);
  path_.assign(successors_.size(), 0.0);
}

// Less than 0.5 ms or 30% of the calling thread's time on other threads counts as none (an
// idle oneTBB worker spins for a while before it sleeps).
void CriticalPathSchedule::learn(std::size_t k, double wall_s, double thread_cpu_s, double process_cpu_s, bool alone) {
  constexpr double kWeight = 0.3;
  cost_s_[k] = cost_s_[k] == 0.0 ? wall_s : (1 - kWeight) * cost_s_[k] + kWeight * wall_s;
  if (!alone) return;
  const double others = std::max(0.0, process_cpu_s - thread_cpu_s);
  const double extra = (others < 5e-4 || others < 0.3 * thread_cpu_s) ? 0.0 : others / std::max(thread_cpu_s, 1e-9);
  extra_threads_[k] = extra_threads_[k] < 0 ? extra : (1 - kWeight) * extra_threads_[k] + kWeight * extra;
}

void CriticalPathSchedule::begin_tick() {
  for (auto it = order_.rbegin(); it != order_.rend(); ++it) {
    double longest = 0.0;
    for (std::size_t s : successors_[*it]) longest = std::max(longest, path_[s]);
    path_[*it] = cost_s_[*it] + longest;
  }
}

int CriticalPathSchedule::holds(std::size_t k, int threads) const {
  if (extra_threads_[k] < 0) return threads;
  return std::clamp(1 + int(std::ceil(extra_threads_[k] - 0.3)), 1, threads);
}

std::size_t CriticalPathSchedule::startable(std::vector<std::size_t>& ready, int running, int held, int threads,
                                            const std::vector<char>& hold_none) const {
  std::sort(ready.begin(), ready.end(),
            [&](std::size_t a, std::size_t b) { return path_[a] != path_[b] ? path_[a] > path_[b] : a < b; });
  std::size_t n = 0;
  for (; n < ready.size(); ++n) {
    const int h = hold_none[ready[n]] ? 0 : holds(ready[n], threads);
    if (running > 0 && held + h > threads) break;   // the more critical node waits for room; none passes it
    held += h;
    ++running;
  }
  return n;
}

// Every node of the tick starts when the last of its inputs' nodes is done, so a long branch
// never waits for a short one at a level boundary (head poses and the map of the markerless
// demo run side by side, the objects start when the heads are done while the map is still
// being built). A node whose upstream node failed does not run (nor do its descendants), the
// other nodes of the tick do, and the failure reported is the first in level order: the
// serial run follows the same rule, so both give the same outputs.
//
// Which ready node starts first is critical-path list scheduling: the ready node with the
// longest remaining path (its own average wall time plus the longest path of its successors,
// from the ticks before; ties and the first tick in declaration order) starts first. oneTBB
// does not preempt, so a node that spreads its own work over the threads (head_pose.normalise's
// anchors) would lose the free thread to a less critical node started beside it. Each running
// node therefore holds as many threads as it was measured to keep busy (1 + its extra threads,
// at most all of them; a node not yet measured alone holds all, so the first tick runs one node
// after another and measures each), and a ready node starts only while the threads held leave
// room for it, or when nothing runs. The next ready node in priority order waits for room
// rather than being passed by a less critical one.
void Executor::run_tick_parallel(std::int64_t tick, bool finishing) {
  const std::size_t N = g_.nodes.size();
  const int threads = std::max(1, std::min<int>(tbb::this_task_arena::max_concurrency(),
                                                int(tbb::global_control::active_value(
                                                    tbb::global_control::max_allowed_parallelism))));
  schedule_.begin_tick();
  std::mutex m;   // guards everything below and the schedule's learning
  std::vector<int> waiting(in_edges_);
  std::vector<char> skipped(N, 0);   // an upstream node failed this tick: runs nothing, holds no thread
  std::vector<std::size_t> ready;
  std::vector<int> holds(N, 0);
  std::vector<std::uint64_t> started_at(N, 0);
  std::vector<char> started_alone(N, 0);
  int held = 0, running = 0;
  std::uint64_t starts = 0;
  tbb::task_group tasks;
  std::function<void()> dispatch;   // with m held
  const auto finished = [&](std::size_t k) {
    std::lock_guard<std::mutex> lock(m);
    held -= holds[k];
    --running;
    if (sampled_[k])
      schedule_.learn(k, last_wall_s_[k], last_thread_cpu_s_[k], last_process_cpu_s_[k],
                      started_alone[k] && starts == started_at[k]);
    const bool stop = skipped[k] || error_kind_[k];
    for (std::size_t s : successors_[k]) {
      if (stop) skipped[s] = 1;
      if (--waiting[s] == 0) ready.push_back(s);
    }
    dispatch();
  };
  dispatch = [&] {
    const std::size_t n = schedule_.startable(ready, running, held, threads, skipped);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = ready[i];
      const bool skip = skipped[k];
      holds[k] = skip ? 0 : schedule_.holds(k, threads);
      held += holds[k];
      ++running;
      started_at[k] = ++starts;
      started_alone[k] = running == 1;
      tasks.run([&, k, skip] {
        if (skip)
          sampled_[k] = 0;
        else
          run_node(k, tick, finishing);
        finished(k);
      });
    }
    ready.erase(ready.begin(), ready.begin() + std::ptrdiff_t(n));
  };
  {
    std::lock_guard<std::mutex> lock(m);
    for (std::size_t k = 0; k < N; ++k)
      if (in_edges_[k] == 0) ready.push_back(k);
    dispatch();
  }
  tasks.wait();
}

void Executor::run_tick(std::int64_t tick, bool finishing, RunResult& r) {
  if (opt_.parallel) {
    run_tick_parallel(tick, finishing);
  } else {
    // The same rule one node after another, in level order.
    std::vector<char> skipped(g_.nodes.size(), 0);
    for (const auto& level : levels_)
      for (std::size_t k : level) {
        if (!skipped[k]) run_node(k, tick, finishing);
        if (skipped[k] || error_kind_[k])
          for (std::size_t s : successors_[k]) skipped[s] = 1;
      }
  }
  std::size_t first = g_.nodes.size();
  for (std::size_t k = 0; k < g_.nodes.size(); ++k)
    if (error_kind_[k] && (first == g_.nodes.size() || rank_[k] < rank_[first])) first = k;
  if (first < g_.nodes.size()) {
    r.ok = false;
    r.failed_node = g_.nodes[first].name;
    r.error = errors_[first];
    r.invalid_input = error_kind_[first] == 1;
    return;
  }
  // Metrics and source hashes of this tick, in node order (deterministic).
  for (std::size_t k = 0; k < g_.nodes.size(); ++k) {
    auto& node = g_.nodes[k];
    if (!node.instance || !active_[k]) continue;
    const auto& outs = node.instance->outputs();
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
      for (const auto& s : node.instance->outputs()) slots.push_back(s.message);
      rec.outputs[node.name] = std::move(slots);
    }
    opt_.record->push_back(std::move(rec));
  }
}

RunResult Executor::run() {
  keep_freed_buffers();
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
    node.instance->configure(splitmix64(opt_.seed ^ std::hash<std::string>{}(node.name)), opt_.out_dir, &host);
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
    const double loop_cpu_start = process_cpu_seconds();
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
    r.loop_cpu_seconds = process_cpu_seconds() - loop_cpu_start;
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
  for (std::size_t k = 0; k < g_.nodes.size(); ++k) r.timing.push_back({g_.nodes[k].name, samples_[k], cpu_samples_[k]});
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
