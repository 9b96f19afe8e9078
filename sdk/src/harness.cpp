#include "perspecta/testing/harness.hpp"

#include <atomic>
#include <chrono>

namespace perspecta::testing {

namespace {
std::unique_ptr<NodeInstance> make_instance(std::unique_ptr<Node> node, const std::string& name) {
  if (!node) throw RuntimeFailure("harness: null node");
  return std::make_unique<NodeInstance>(
      std::unique_ptr<Node, NodeInstance::Deleter>(node.release(), [](Node* n) { delete n; }), name);
}

std::filesystem::path fresh_temp_dir() {
  static std::atomic<int> counter{0};
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  auto dir = std::filesystem::temp_directory_path() /
             ("perspecta-harness-" + std::to_string(stamp) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  return dir;
}

// The kinds given to Harness::provide, as the parameter binder sees them: their tables are
// bound against their specs; roles are not known (factories have none), so not checked.
class ProvidedPlugins : public NestedPlugins {
 public:
  explicit ProvidedPlugins(const std::map<std::string, Harness::Factory>& factories) : factories_(factories) {}
  std::optional<std::string> role_of(const std::string&, std::string*) const override { return std::string(); }
  std::unique_ptr<NodeInstance> probe(const std::string& kind) const override {
    auto it = factories_.find(kind);
    return it == factories_.end() ? nullptr : make_instance(it->second(), kind);
  }

 private:
  const std::map<std::string, Harness::Factory>& factories_;
};
}  // namespace

Harness::Harness(std::unique_ptr<Node> node, std::string name)
    : inst_(make_instance(std::move(node), name)), name_(std::move(name)) {}

Harness::Harness(std::unique_ptr<NodeInstance> instance) : inst_(std::move(instance)) {
  if (!inst_) throw RuntimeFailure("harness: null node instance");
  name_ = inst_->name();
}

Harness::~Harness() = default;

Harness& Harness::param(const std::string& name, ParamValue value) {
  params_[name] = std::move(value);
  return *this;
}
Harness& Harness::seed(std::uint64_t s) {
  seed_ = s;
  return *this;
}
Harness& Harness::output_dir(std::filesystem::path dir) {
  out_dir_ = std::move(dir);
  return *this;
}
Harness& Harness::provide(const std::string& kind, Factory factory) {
  factories_[kind] = std::move(factory);
  return *this;
}

Harness& Harness::open() {
  if (out_dir_.empty()) out_dir_ = fresh_temp_dir();
  inst_->configure(seed_, out_dir_, this);
  const ProvidedPlugins plugins(factories_);
  BindOptions options;
  options.plugins = &plugins;
  ParamBinder binder(inst_->spec(), options);
  for (const auto& [key, v] : params_) binder.set(key, v);
  if (auto problems = inst_->assign(binder.bind()); !problems.empty()) {
    std::string msg = name_ + ": invalid parameters:";
    for (const auto& e : problems) msg += "\n  " + e.str();
    throw InvalidInput(msg);
  }
  inst_->open();
  opened_ = true;
  return *this;
}

Harness& Harness::push(const std::string& port, MessagePtr message) {
  inst_->set_input(port, std::move(message));
  pushed_ = true;
  return *this;
}

bool Harness::tick() {
  if (!opened_) open();
  last_ = host::run_tick(*inst_, {tick_++, false, !pushed_});
  if (last_.exception) std::rethrow_exception(last_.exception);
  if (!last_.ran && !last_.missing.empty())
    throw RuntimeFailure(name_ + ": input '" + last_.missing +
                         "' has no message this tick (a graph does not run the node on such a tick)");
  return !last_.ended;
}

void Harness::finish() {
  end_stream();
  close();
}

void Harness::close() {
  if (closed_ || !opened_) return;
  closed_ = true;
  inst_->close();
}

void Harness::end_stream() {
  if (!opened_) open();
  if (finished_) return;
  finished_ = true;
  last_ = host::run_tick(*inst_, {tick_, true, !pushed_});
  if (last_.exception) std::rethrow_exception(last_.exception);
}

MessagePtr Harness::output_message(const std::string& port) const { return inst_->output(port); }

std::unique_ptr<EmbeddedNode> Harness::create_node(const std::string& kind, const ParamTable& params,
                                                   const std::string& name) {
  auto it = factories_.find(kind);
  if (it == factories_.end())
    throw InvalidInput("harness: no factory for nested node kind '" + kind + "' (use Harness::provide)");
  auto inst = make_instance(it->second(), name);
  const ProvidedPlugins plugins(factories_);
  bind_table(*inst, kind, params, name, &plugins);
  inst->configure(seed_, out_dir_, this);
  inst->open();
  return inst;
}

}  // namespace perspecta::testing
