// Defaults declared once (issue 14, step 4): for every plugin kind the build has, a node
// bound with no parameters and a node bound with every parameter written out as
// `perspecta describe` shows its default must be the same node: the same value of every
// parameter after binding and the same ports. A default that does not read back as
// itself, or that its own declaration refuses (range, choices, size, files), fails here.
#include <gtest/gtest.h>

#include <sstream>

#include "perspecta/core/describe.hpp"
#include "perspecta/core/graph.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "perspecta/param_binder.hpp"
#include "described_defaults.hpp"

namespace {

using namespace perspecta;
using perspecta::core::PluginRegistry;

std::string ports(const Spec& s) {
  std::string out;
  for (const auto& p : s.inputs()) out += "in " + p.name + ":" + p.type + (p.required ? "!" : "") + " ";
  for (const auto& p : s.outputs()) out += "out " + p.name + ":" + p.type + " ";
  return out;
}

std::string problems(const std::vector<ParamProblem>& v) {
  std::string s;
  for (const auto& p : v) s += "\n  " + p.str();
  return s;
}

TEST(DefaultsDeclaredOnce, EveryKindBindsTheSameWithItsDescribedDefaultsWrittenOut) {
  PluginRegistry registry;
  for (const auto& p : PluginRegistry::default_search_path()) registry.add_path(p);
  const std::vector<std::string> kinds = registry.kinds();
  ASSERT_GE(kinds.size(), 20u) << "the build's plugins were not found";
  const core::RegistryPlugins plugins(registry);
  std::size_t params = 0;
  for (const auto& kind : kinds) {
    SCOPED_TRACE(kind);
    const auto defaults = perspecta_test::described_defaults(core::describe_text(registry, kind));

    auto implicit = registry.create(kind, kind);
    BindOptions options;
    options.owner = kind;
    options.plugins = &plugins;
    const BindResult a = ParamBinder(implicit->spec(), options).bind();
    const auto implicit_problems = implicit->assign(a);

    auto explicit_ = registry.create(kind, kind);
    ParamBinder written(explicit_->spec(), options);
    for (const auto& [name, text] : defaults) written.set(name, ParamSource::from_text(text));
    params += defaults.size();
    const BindResult b = written.bind();
    const auto explicit_problems = explicit_->assign(b);

    // Required parameters are missing in both: the same problems, nothing else.
    std::vector<std::string> pa, pb;
    for (const auto& p : implicit_problems) pa.push_back(p.str());
    for (const auto& p : explicit_problems) pb.push_back(p.str());
    EXPECT_EQ(pa, pb) << "with no parameters:" << problems(implicit_problems)
                      << "\nwith the described defaults:" << problems(explicit_problems);
    for (const auto& [name, v] : implicit->resolved()) {
      auto it = explicit_->resolved().find(name);
      if (it == explicit_->resolved().end()) continue;   // reported above
      EXPECT_EQ(ParamSpec::format(it->second), ParamSpec::format(v)) << name;
      const auto d = defaults.find(name);
      EXPECT_TRUE(it->second == v) << name << ": described default '" << (d == defaults.end() ? "?" : d->second)
                                   << "' does not bind to the declared default " << ParamSpec::format(v);
    }
    EXPECT_EQ(implicit->resolved().size(), explicit_->resolved().size());
    EXPECT_EQ(ports(implicit->spec()), ports(explicit_->spec()));
  }
  EXPECT_GE(params, 100u);
}

}  // namespace
