#include "perspecta/host/tick.hpp"

#include <chrono>

#include <time.h>

#include "perspecta/host/context_access.hpp"

namespace perspecta::host {

namespace {
double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
}  // namespace

std::vector<std::pair<std::string, std::shared_ptr<const Metrics>>> emitted_metrics(const NodeInstance& node) {
  std::vector<std::pair<std::string, std::shared_ptr<const Metrics>>> out;
  for (const auto& s : node.outputs())
    if (s.message && s.message->type_name() == Metrics::kType)
      out.emplace_back(s.name, std::static_pointer_cast<const Metrics>(s.message));
  return out;
}

TickResult run_tick(NodeInstance& node, const TickOptions& options) {
  TickResult r;
  Context& ctx = node.context();
  ContextAccess::begin_tick(ctx, options.tick, options.finishing);
  ContextAccess::clear_outputs(ctx);

  // Step 2: does the node run on this tick?
  bool any = false;
  const auto& slots = ContextAccess::inputs(ctx);
  const auto& ports = node.spec().inputs();
  for (std::size_t s = 0; s < slots.size(); ++s) {
    any = any || slots[s].message;
    if (r.missing.empty() && s < ports.size() && ports[s].required && !slots[s].message) r.missing = ports[s].name;
  }
  const bool ready = r.missing.empty();
  if (!any) r.missing.clear();   // nothing came: not run, and nothing is missing either
  bool run = false;
  if (options.finishing)
    run = any && ready;
  else if (options.source)
    run = !ctx.stream_ended();
  else
    run = any && ready;
  if (run) r.missing.clear();

  try {
    if (run) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
      const double p0 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
      node.node().process(ctx);
      r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.thread_cpu_s = cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - c0;
      r.process_cpu_s = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - p0;
      r.ran = true;
      // Step 4: a source that ended its stream this tick emitted no frame.
      if (options.source && !options.finishing && ctx.stream_ended()) ContextAccess::clear_outputs(ctx);
    }
    if (options.finishing) {
      node.finish();
      r.finished = true;
    }
  } catch (const InvalidInput& e) {
    r.failure = TickResult::Failure::invalid_input;
    r.error = e.what();
    r.exception = std::current_exception();
  } catch (const std::exception& e) {
    r.failure = TickResult::Failure::runtime;
    r.error = e.what();
    r.exception = std::current_exception();
  } catch (...) {
    r.failure = TickResult::Failure::runtime;
    r.error = "unknown exception";
    r.exception = std::current_exception();
  }
  r.ended = ctx.stream_ended();
  ContextAccess::clear_inputs(ctx);
  r.metrics = emitted_metrics(node);
  return r;
}

}  // namespace perspecta::host
