#include "perspecta/cdr/msg_definition.hpp"

#include <set>
#include <sstream>
#include <stdexcept>

#include "perspecta/data_text.hpp"

namespace perspecta::cdr {
namespace {

const std::map<std::string, Primitive>& primitives() {
  static const std::map<std::string, Primitive> m = {
      {"bool", Primitive::Bool},       {"byte", Primitive::Byte},       {"char", Primitive::Char},
      {"int8", Primitive::Int8},       {"uint8", Primitive::Uint8},     {"int16", Primitive::Int16},
      {"uint16", Primitive::Uint16},   {"int32", Primitive::Int32},     {"uint32", Primitive::Uint32},
      {"int64", Primitive::Int64},     {"uint64", Primitive::Uint64},   {"float32", Primitive::Float32},
      {"float64", Primitive::Float64}, {"string", Primitive::String},   {"wstring", Primitive::WString}};
  return m;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// The line without its comment ('#' outside quotes).
std::string strip_comment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      return line.substr(0, i);
    }
  }
  return line;
}

std::string package_of(const std::string& type) { return type.substr(0, type.find('/')); }

std::uint64_t parse_size(const std::string& s, const std::string& where) {
  try {
    std::size_t used = 0;
    const unsigned long long v = std::stoull(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw std::invalid_argument(where + ": array size '" + escape_invalid_utf8(s) + "' is not a number");
  }
}

FieldDef parse_field(const std::string& type_token, const std::string& name, const std::string& package,
                     const std::string& where) {
  FieldDef f;
  f.name = name;
  std::string base = type_token;
  const auto bracket = base.find('[');
  if (bracket != std::string::npos) {
    if (base.back() != ']') throw std::invalid_argument(where + ": unclosed '[' in type '" + escape_invalid_utf8(type_token) + "'");
    const std::string inside = base.substr(bracket + 1, base.size() - bracket - 2);
    base = base.substr(0, bracket);
    if (inside.empty()) {
      f.array = FieldDef::Array::Unbounded;
    } else if (inside.rfind("<=", 0) == 0) {
      f.array = FieldDef::Array::Bounded;
      f.array_size = parse_size(inside.substr(2), where);
    } else {
      f.array = FieldDef::Array::Fixed;
      f.array_size = parse_size(inside, where);
    }
  }
  const auto bound = base.find("<=");  // bounded string: string<=10
  if (bound != std::string::npos) base = base.substr(0, bound);
  const auto p = primitives().find(base);
  if (p != primitives().end()) {
    f.primitive = p->second;
  } else if (base == "time" || base == "duration") {  // ROS 1 names some definitions still use
    f.type = base == "time" ? "builtin_interfaces/msg/Time" : "builtin_interfaces/msg/Duration";
  } else if (base == "Header") {
    f.type = "std_msgs/msg/Header";
  } else if (base.find('/') == std::string::npos) {
    f.type = package + "/msg/" + base;
  } else {
    f.type = MessageRegistry::normalise_type(base);
  }
  if (base.empty()) throw std::invalid_argument(where + ": empty type");
  return f;
}

}  // namespace

std::string MessageRegistry::normalise_type(const std::string& type) {
  const auto first = type.find('/');
  if (first == std::string::npos) return type;
  if (type.find('/', first + 1) != std::string::npos) return type;  // already pkg/msg/Name
  return type.substr(0, first) + "/msg/" + type.substr(first + 1);
}

void MessageRegistry::add_definition(const std::string& root_type, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  MessageDef current;
  current.name = normalise_type(root_type);
  int line_no = 0;
  auto finish = [&]() {
    if (!current.name.empty()) types_[current.name] = current;
  };
  bool expect_msg_line = false;
  while (std::getline(in, line)) {
    ++line_no;
    // Definition text comes from the bag: invalid UTF-8 in it is escaped, never copied into a message.
    const std::string where = escape_invalid_utf8(root_type) + " definition line " + std::to_string(line_no) + " '" +
                              escape_invalid_utf8(trim(line)) + "'";
    std::string content = trim(strip_comment(line));
    if (content.empty()) continue;
    if (content.find_first_not_of('=') == std::string::npos && content.size() >= 3) {
      finish();
      current = MessageDef{};
      expect_msg_line = true;
      continue;
    }
    if (expect_msg_line) {
      if (content.rfind("MSG:", 0) != 0) throw std::invalid_argument(where + ": expected 'MSG: pkg/Type' after a separator");
      current.name = normalise_type(trim(content.substr(4)));
      expect_msg_line = false;
      continue;
    }
    std::istringstream tokens(content);
    std::string type_token, name, rest;
    tokens >> type_token >> name;
    std::getline(tokens, rest);
    rest = trim(rest);
    if (name.empty()) throw std::invalid_argument(where + ": expected 'TYPE NAME'");
    if (name.find('=') != std::string::npos || rest.rfind("=", 0) == 0) continue;  // a constant
    current.fields.push_back(parse_field(type_token, name, package_of(current.name), where));
  }
  if (expect_msg_line)
    throw std::invalid_argument(escape_invalid_utf8(root_type) + " definition: separator without a 'MSG:' line");
  finish();
}

const MessageDef& MessageRegistry::get(const std::string& type) const {
  const auto it = types_.find(normalise_type(type));
  if (it == types_.end()) throw std::out_of_range("no message definition for type '" + escape_invalid_utf8(type) + "'");
  return it->second;
}

std::vector<std::string> MessageRegistry::missing_types() const {
  std::set<std::string> missing;
  for (const auto& [name, def] : types_) {
    for (const auto& f : def.fields) {
      if (f.primitive == Primitive::None && !types_.count(f.type)) missing.insert(f.type);
    }
  }
  return {missing.begin(), missing.end()};
}

}  // namespace perspecta::cdr
