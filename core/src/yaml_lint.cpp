#include "perspecta/core/yaml_lint.hpp"

#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include "perspecta/data_text.hpp"
#include "perspecta/yaml_syntax.hpp"

namespace perspecta::core {

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 when it is invalid.
std::size_t utf8_sequence(const std::string& s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n;
  unsigned cp;
  if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F;
  else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F;
  else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07;
  else return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3F);
  }
  const unsigned min_cp[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < min_cp[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

class LintHandler : public YAML::EventHandler {
 public:
  explicit LintHandler(std::string file) : file_(std::move(file)) {}

  std::vector<Diagnostic> out;
  int documents = 0;
  // yaml-cpp 0.7 can report empty documents at one place for ever (a stray ',' at the start
  // of a block, found by fuzz_config): a document that starts where the last one started
  // means the parser does not move on.
  bool stuck = false;
  int stuck_pos = -1;   // byte offset of that place

  void OnDocumentStart(const YAML::Mark& m) override {
    if (documents > 0 && m.pos == last_document_pos_) {
      stuck = true;
      stuck_pos = m.pos;
      add(m, "", "YAML syntax error: the parser cannot go on here");
      return;
    }
    last_document_pos_ = m.pos;
    if (++documents == 2)
      add(m, "", "a second YAML document (after '---'); a config file holds one document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t a) override {
    remember(a, false, "");
    if (key_position()) return key_is_not_a_name(m, "nothing (null)");
    value_done();
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t a) override {
    const auto it = anchors_.find(a);
    const bool scalar = it != anchors_.end() && it->second.scalar;
    if (key_position()) {
      if (!scalar) return key_is_not_a_name(m, "an alias of a map or list");
      return key(m, it->second.value);
    }
    value_done();
  }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t a, const std::string& value) override {
    remember(a, true, value);
    if (!valid_utf8(value))
      add(m, value_path(), std::string(key_position() ? "name" : "value") + " '" + printable_utf8(value) +
                               "' is not valid UTF-8 (invalid bytes shown as U+FFFD)");
    if (key_position()) return key(m, value);
    value_done();
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    open(m, a, false, "a list");
  }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t a, YAML::EmitterStyle::value) override {
    open(m, a, true, "a map");
  }
  void OnSequenceEnd() override { close(); }
  void OnMapEnd() override { close(); }

 private:
  int last_document_pos_ = -1;
  struct Frame {
    bool map = false;
    bool in_key = false;          // this collection is itself a key (reported; its content is not)
    std::string path;             // key path of this collection
    bool expect_key = true;       // maps: the next event is a key
    std::string key;              // maps: the current key
    std::size_t index = 0;        // lists: the current element
    std::map<std::string, YAML::Mark> keys;   // maps: keys seen, for duplicates
  };
  struct Anchor {
    bool scalar = false;
    std::string value;
  };

  bool inside_key() const { return !stack_.empty() && stack_.back().in_key; }
  bool key_position() const { return !stack_.empty() && stack_.back().map && stack_.back().expect_key && !inside_key(); }

  std::string value_path() const {
    if (stack_.empty()) return "";
    const Frame& f = stack_.back();
    if (!f.map) return f.path + "[" + std::to_string(f.index) + "]";
    if (f.expect_key) return f.path;
    return f.path.empty() ? f.key : f.path + "." + f.key;
  }
  void add(const YAML::Mark& m, std::string path, std::string message) {
    if (out.size() >= kMaxReported) return;
    out.push_back(Diagnostic{file_, m.line + 1, m.column + 1, printable_utf8(path), std::move(message)});
  }
  void remember(YAML::anchor_t a, bool scalar, const std::string& value) {
    if (a != YAML::NullAnchor) anchors_[a] = Anchor{scalar, value};
  }
  void key(const YAML::Mark& m, const std::string& k) {
    Frame& f = stack_.back();
    const std::string path = f.path.empty() ? k : f.path + "." + k;
    if (k.size() > kMaxNameBytes)
      add(m, f.path, "a name of " + std::to_string(k.size()) + " bytes; names are at most " +
                         std::to_string(kMaxNameBytes) + " bytes");
    if (auto [it, fresh] = f.keys.emplace(k, m); !fresh)
      add(m, path, "duplicate key '" + printable_utf8(k) + "' (first written at line " +
                       std::to_string(it->second.line + 1) + ")");
    f.key = k.size() > kMaxNameBytes ? k.substr(0, 32) + "..." : k;
    f.expect_key = false;
  }
  void key_is_not_a_name(const YAML::Mark& m, const std::string& what) {
    add(m, stack_.back().path, "a key must be a name, got " + what);
    key(m, "?");
    stack_.back().keys.erase("?");
  }
  // The value (or list element) at the top of the stack is complete.
  void value_done() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.map) f.expect_key = true;
    else ++f.index;
  }
  void open(const YAML::Mark& m, YAML::anchor_t a, bool map, const char* what) {
    remember(a, false, "");
    Frame f;
    f.map = map;
    f.in_key = inside_key() || key_position();
    if (key_position()) add(m, stack_.back().path, std::string("a key must be a name, got ") + what);
    if (!f.in_key) f.path = value_path();
    stack_.push_back(std::move(f));
  }
  void close() {
    const bool was_key = stack_.back().in_key;
    stack_.pop_back();
    if (stack_.empty()) return;
    if (was_key && !inside_key()) {
      key(YAML::Mark(), "?");
      stack_.back().keys.erase("?");
      return;
    }
    value_done();
  }

  static constexpr std::size_t kMaxReported = 100;
  std::string file_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, Anchor> anchors_;
};

}  // namespace

bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string printable_utf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_sequence(s, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(s, i, n);
      i += n;
    }
  }
  return out;
}

std::vector<Diagnostic> lint_yaml(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  LintHandler h(file);
  try {
    YAML::Parser parser(in);
    while (!h.stuck && parser.HandleNextDocument(h)) {
    }
    if (h.stuck && h.stuck_pos >= 0 && std::size_t(h.stuck_pos) < text.size()) {
      // Name what stops it: the first character from there that is not white space.
      const auto at = text.find_first_not_of(" \t\r\n", std::size_t(h.stuck_pos));
      if (at != std::string::npos) h.out.back().message += ": unexpected " + quoted_text(text.substr(at, 1));
    }
  } catch (const YAML::Exception& e) {
    const YamlSyntaxError y = yaml_syntax_error(e);
    h.out.push_back(Diagnostic{file, y.line, y.column, "", y.message});
  }
  return h.out;
}

}  // namespace perspecta::core
