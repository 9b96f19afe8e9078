#include "perspecta/roles/sink.hpp"

namespace perspecta {

namespace fs = std::filesystem;

namespace {
// Creates `dir` (and its parents); throws InvalidInput naming the node and the folder.
void make_folder(const Context& c, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    throw InvalidInput(c.node_name() + ": " + Sink::kPathParam + ": cannot create the folder " + dir.string() +
                       (ec ? ": " + ec.message() : std::string(": a file of that name is in the way")));
}
}  // namespace

ParamSpec& Sink::declare_output_folder(Spec& s, std::string what) {
  return declare_output_path(s, std::move(what) + " (default: the node's run folder)");
}

ParamSpec& Sink::declare_output_file(Spec& s, const std::string& default_name, std::string what) {
  return declare_output_path(s, std::move(what) + " (default: " + default_name + " in the node's run folder)");
}

ParamSpec& Sink::declare_output_path(Spec& s, std::string doc) {
  return s.param(path_, kPathParam, std::move(doc), "").output_path();
}

fs::path Sink::output_folder(Context& c) const {
  const fs::path dir = path_.empty() ? c.output_dir() : fs::path(path_);
  make_folder(c, dir);
  return dir;
}

fs::path Sink::output_file(Context& c, const std::string& default_name) const {
  const fs::path file = path_.empty() ? c.output_dir() / default_name : fs::path(path_);
  if (file.has_parent_path()) make_folder(c, file.parent_path());
  std::error_code ec;
  if (fs::is_directory(file, ec))
    throw InvalidInput(c.node_name() + ": " + kPathParam + ": " + file.string() + " is a folder, not a file");
  return file;
}

}  // namespace perspecta
