// Role: sink. Writes what reaches its inputs (files, a network) and emits nothing the graph
// needs (at most its own statistics). What sinks share lives here:
//
// - the output location: a file sink declares `path` with declare_output_file (default: a file
//   of the node's run folder), a folder sink with declare_output_folder (default: the node's
//   run folder), and resolves it at open with output_file / output_folder, which create the
//   folder and name the path in an InvalidInput when they cannot;
// - the end of the stream: finish() leaves every file complete (written, flushed and closed,
//   or flushed so that close() adds nothing), so a reader of the run folder after the run
//   never sees a partial file. Sinks that write only at the end (batch sinks) write in finish().
//
//   class MySink : public perspecta::Sink {
//     void setup(Spec& s) override { s.optional_input<Objects>("objects"); declare_output_folder(s); }
//     void open(Context& c) override { folder_ = output_folder(c); }
//     void process(Context& c) override { ... write into folder_ ... }
//   };
//
// Network sinks (sink.foxglove, dds.publish) have no output path. The conformance suite:
// perspecta/testing/conformance/sink.hpp.
#pragma once

#include <filesystem>
#include <string>

#include "perspecta/node.hpp"

namespace perspecta {

class Sink : public Node {
 public:
  static constexpr const char* kRole = "sink";
  // The name of the output-location parameter every file or folder sink declares.
  static constexpr const char* kPathParam = "path";

 protected:
  // Declares `path`: the output folder, by default the node's run folder.
  ParamSpec& declare_output_folder(Spec& s, std::string what = "output folder");
  // Declares `path`: the output file, by default `default_name` in the node's run folder.
  ParamSpec& declare_output_file(Spec& s, const std::string& default_name, std::string what = "output file");
  // Declares `path` with the caller's own description (a sink whose path is a file or a folder
  // depending on another parameter); resolve it with output_file or output_folder.
  ParamSpec& declare_output_path(Spec& s, std::string doc);

  // The output folder (created): `path`, or the node's run folder when `path` is empty.
  std::filesystem::path output_folder(Context& c) const;
  // The output file (its folder created): `path`, or `default_name` in the node's run folder.
  std::filesystem::path output_file(Context& c, const std::string& default_name) const;
  // The `path` parameter as bound ("" = the default location).
  const std::string& path_param() const { return path_; }

 private:
  std::string path_;
};

}  // namespace perspecta
