// The YAML layer against hostile input (issue 16): every problem is exit 2 with
// file:line:column and key path, nothing runs, and no library's exception text reaches
// the user. Each test holds the reproducer of one finding.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "yaml_place.hpp"

namespace fs = std::filesystem;
using perspecta_test::place_of;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const std::string kChain =
    "perspecta: 1\n"
    "nodes:\n"
    "  count: { plugin: test.counter, params: { frames: 2 } }\n"
    "  add: { plugin: test.add, inputs: { a: count.value }, params: { offset: 1 } }\n"
    "  m: { plugin: test.metric, inputs: { in: add.sum } }\n";

fs::path write_config(const std::string& name, const std::string& text) {
  return perspecta_test::write_config("yaml-" + name, text);
}

// Validate and run refuse the config with exit 2, each expected "line:col: message" in
// the output, and no library text.
void expect_refused(const std::string& name, const std::string& text, const std::vector<std::string>& expected) {
  const fs::path g = write_config(name, text);
  for (const std::string cmd : {"validate ", "run "}) {
    const auto r = run_perspecta(cmd + g.string() + (cmd == "run " ? " --quiet --out " + (g.parent_path() / "run").string() : ""));
    EXPECT_EQ(r.exit_code, 2) << name << " " << cmd << r.err;
    for (const auto& e : expected) EXPECT_NE(r.err.find(g.string() + ":" + e), std::string::npos) << name << ": missing " << e << "\n" << r.err;
    for (const char* leak : {"yaml-cpp", "bad conversion", "json.exception"})
      EXPECT_EQ(r.err.find(leak), std::string::npos) << name << " leaks '" << leak << "':\n" << r.err;
    EXPECT_FALSE(fs::exists(g.parent_path() / "run")) << name;
  }
}

TEST(NonScalarKeys, AreLocatedWithTheirKeyPathWherever) {
  const std::string top = "[a, b]: 1\n" + kChain;
  expect_refused("key-top", top, {place_of(top, "[a, b]") + ": a key must be a name, got a list"});
  const std::string node = kChain + "  { x: 1 }: { plugin: test.counter }\n";
  expect_refused("key-node", node, {place_of(node, "{ x: 1 }") + ": nodes: a key must be a name, got a map"});
  const std::string param = kChain + "  n: { plugin: test.counter, params: { [frames]: 1 } }\n";
  expect_refused("key-param", param, {place_of(param, "[frames]") + ": nodes.n.params: a key must be a name, got a list"});
  const std::string port = kChain + "  n: { plugin: test.metric, inputs: { [in]: count.value } }\n";
  expect_refused("key-port", port, {place_of(port, "[in]") + ": nodes.n.inputs: a key must be a name, got a list"});
  const std::string variant = kChain + "variants:\n  [v]: {}\n";
  expect_refused("key-variant", variant, {place_of(variant, "[v]") + ": variants: a key must be a name, got a list"});
  const std::string nested = kChain + "  n: { plugin: test.counter, params: { frames: { [deep]: 1 } } }\n";
  expect_refused("key-nested", nested, {place_of(nested, "[deep]") + ": nodes.n.params.frames: a key must be a name"});
  const std::string null_key = kChain + "  ~: { plugin: test.counter }\n";
  expect_refused("key-null", null_key, {place_of(null_key, "~") + ": nodes: a key must be a name, got nothing"});
  const std::string alias = "base: &m { a: 1 }\n" + kChain + "  *m : { plugin: test.counter }\n";
  expect_refused("key-alias", alias, {place_of(alias, "*m") + ": nodes: a key must be a name, got an alias of a map"});
}

TEST(NonScalarKeys, SweepParamAndNodeMustBeNames) {
  const std::string text = kChain + "sweep: { node: add, param: [offset], values: [1] }\n";
  expect_refused("sweep-param", text, {place_of(text, "[offset]") + ": sweep.param: expected a parameter name, got a list"});
  const std::string node = kChain + "sweep: { node: { a: 1 }, param: offset, values: [1] }\n";
  expect_refused("sweep-node", node, {place_of(node, "{ a: 1 }") + ": sweep.node: expected a node name, got a map"});
}

TEST(InvalidUtf8, InANameOrAValueIsLocated) {
  const std::string name = kChain + "  bad\xff: { plugin: test.counter }\n";
  expect_refused("utf8-name", name, {place_of(name, "bad\xff") + ": nodes: name 'bad\xEF\xBF\xBD' is not valid UTF-8"});
  const std::string value = kChain + "  n: { plugin: \"test.co\xc3\x28unter\" }\n";
  expect_refused("utf8-value", value, {place_of(value, "\"test.co") + ": nodes.n.plugin: value 'test.co\xEF\xBF\xBD(unter' is not valid UTF-8"});
  const std::string overlong = kChain + "description: \"\xc0\xaf\"\n";
  expect_refused("utf8-overlong", overlong, {place_of(overlong, "\"\xc0") + ": description: value"});
}

TEST(InvalidUtf8, RunJsonIsWrittenWithTheBytesReplaced) {
  const fs::path g = write_config("utf8-run", kChain);
  const fs::path out = g.parent_path() / "run\xff";
  const auto r = run_perspecta("run " + g.string() + " --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(out / "run.json");
  ASSERT_FALSE(text.empty());
  const auto run = nlohmann::json::parse(text);
  EXPECT_NE(run["argv"].dump().find("run\xEF\xBF\xBD"), std::string::npos) << run["argv"].dump();
}

TEST(DuplicatesAndDocuments, ADuplicateKeyIsAnErrorAtItsSecondPlace) {
  const std::string text = kChain + "  add: { plugin: test.counter }\n";
  expect_refused("dup-node", text, {place_of(text, "add: { plugin: test.counter }") + ": nodes.add: duplicate key 'add' (first written at line 4)"});
  const std::string param = kChain + "  n: { plugin: test.counter, params: { frames: 1, frames: 2 } }\n";
  expect_refused("dup-param", param, {place_of(param, "frames", 2) + ": nodes.n.params.frames: duplicate key 'frames'"});
}

TEST(DuplicatesAndDocuments, ASecondDocumentIsAnError) {
  const std::string text = kChain + "---\nperspecta: 1\n";
  expect_refused("two-docs", text, {place_of(text, "---") + ": a second YAML document"});
}

TEST(Names, AnEmptyNodeNameIsAnError) {
  const std::string text = kChain + "  '': { plugin: test.counter }\n";
  expect_refused("empty-name", text, {place_of(text, "''") + ": nodes: a node name cannot be empty"});
}

TEST(Names, AnEmptyFileParameterIsRefusedAtValidation) {
  const std::string text =
      "perspecta: 1\nnodes:\n  r: { plugin: test.reader, params: { path: '' } }\n"
      "  m: { plugin: test.metric, inputs: { in: r.value } }\n";
  expect_refused("empty-path", text, {place_of(text, "''") + ": nodes.r.params.path: empty path; expected a file"});
}

TEST(Caps, OverlongNamesAreRefusedWithTheirLength) {
  const std::string name(1000, 'n');
  const std::string text = kChain + "  " + name + ": { plugin: test.counter }\n";
  expect_refused("long-name", text, {place_of(text, name) + ": nodes: a name of 1000 bytes; names are at most 256 bytes"});
  // Beyond 1024 bytes YAML itself refuses a key (yaml-cpp: "illegal map value"), located.
  const std::string huge = kChain + "  " + std::string(65536, 'n') + ": { plugin: test.counter }\n";
  expect_refused("huge-name", huge, {"6:"});
  const std::string kind(300 * 1000, 'k');
  const std::string plugin = kChain + "  n: { plugin: " + kind + " }\n";
  expect_refused("long-kind", plugin, {place_of(plugin, kind) + ": nodes.n.plugin: a plugin kind of 300000 bytes"});
  const std::string port = kChain + "  n: { plugin: test.metric, inputs: { in: count." + kind + " } }\n";
  expect_refused("long-port", port, {place_of(port, "count.k") + ": nodes.n.inputs.in: expected node.port, got a value of"});
  const std::string path = "perspecta: 1\nnodes:\n  r: { plugin: test.reader, params: { path: " + kind + " } }\n"
                           "  m: { plugin: test.metric, inputs: { in: r.value } }\n";
  expect_refused("long-path", path, {place_of(path, kind) + ": nodes.r.params.path: a path of "});
}

TEST(Caps, AConfigAboveOneMebibyteIsRefusedBeforeParsing) {
  const std::string text = kChain + "  n: { plugin: " + std::string(10 * 1024 * 1024, 'k') + " }\n";
  const fs::path g = write_config("huge-file", text);
  const auto r = run_perspecta("validate " + g.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(g.string() + ": config file of " + std::to_string(text.size()) +
                       " bytes; a config is at most 1048576 bytes (1 MiB)"),
            std::string::npos)
      << r.err;
}

TEST(Caps, AThousandVariantsAreRefused) {
  std::string text = kChain + "variants:\n";
  for (int i = 0; i < 1000; ++i) text += "  v" + std::to_string(i) + ": { add: { params: { offset: 2 } } }\n";
  expect_refused("many-variants", text, {place_of(text, "v0:") + ": variants: 1000 variants; a config defines at most 256"});
}

TEST(SetOverrides, ErrorsNameTheSetArgument) {
  const fs::path g = write_config("set", kChain);
  for (const std::string cmd : {"validate ", "run "}) {
    const auto range = run_perspecta(cmd + g.string() + " --set add.offset=900" +
                                     (cmd == "run " ? " --quiet --out " + (g.parent_path() / "run").string() : ""));
    EXPECT_EQ(range.exit_code, 2) << cmd << range.err;
    EXPECT_NE(range.err.find("--set add.offset=900: nodes.add.params.offset: 900 is above the maximum 100"),
              std::string::npos)
        << cmd << range.err;
  }
  const auto syntax = run_perspecta("validate " + g.string() + " --set 'add.offset=[1'");
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_NE(syntax.err.find("--set add.offset=[1: nodes.add.params.offset: cannot read the value"), std::string::npos)
      << syntax.err;
  const auto node = run_perspecta("validate " + g.string() + " --set ad.offset=1");
  EXPECT_EQ(node.exit_code, 2);
  EXPECT_NE(node.err.find("--set ad.offset=1: nodes.ad.params.offset: unknown node 'ad' (did you mean 'add'?)"),
            std::string::npos)
      << node.err;
}

TEST(SetOverrides, ValidateTakesSet) {
  const auto r = run_perspecta("validate " + write_config("set-ok", kChain).string() + " --set add.offset=3");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace

namespace {

const std::string kReader =
    "perspecta: 1\nnodes:\n  r: { plugin: test.reader, params: { path: PATH } }\n"
    "  m: { plugin: test.metric, inputs: { in: r.value } }\n";

std::string with_path(const std::string& path) {
  std::string s = kReader;
  return s.replace(s.find("PATH"), 4, path);
}

TEST(Variables, AnUnsetVariableIsALocatedError) {
  const std::string text = with_path("'${PERSPECTA_TEST_UNSET}/numbers.txt'");
  expect_refused("unset-var", text,
                 {place_of(text, "'${") + ": nodes.r.params.path: ${PERSPECTA_TEST_UNSET} is not set (set it, or write "
                                         "${PERSPECTA_TEST_UNSET:-default})"});
}

TEST(Variables, ADefaultIsUsedWhenTheVariableIsUnset) {
  const fs::path dir = perspecta_test::temp_dir("var-default");
  std::ofstream(dir / "numbers.txt") << "1\n2\n";
  const fs::path g = write_config("var-default-config", with_path("'${PERSPECTA_TEST_UNSET:-" + dir.string() + "}/numbers.txt'"));
  const auto r = run_perspecta("validate " + g.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace

namespace {

TEST(UnknownPlugin, NamesTheNearestKindsOfItsAreaAndThePluginPath) {
  const std::string text = kChain + "  n: { plugin: test.scal, inputs: { in: count.value } }\n";
  const auto r = run_perspecta("validate " + write_config("unknown-plugin", text).string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":" + place_of(text, "test.scal") + ": nodes.n.plugin: unknown plugin 'test.scal' (did you mean "
                       "'test.scale'?); nearest installed: test.scale, "),
            std::string::npos)
      << r.err;
  // Only the nearest kinds, all of the same area, and where plugins come from.
  const std::string line = r.err.substr(r.err.find("nearest installed: "), r.err.find(" (see") - r.err.find("nearest installed: "));
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 4) << line;
  EXPECT_EQ(line.find("tracker."), std::string::npos) << line;
  EXPECT_NE(r.err.find("add a folder with --plugin-path or the config's plugin_path"), std::string::npos) << r.err;
}

}  // namespace
