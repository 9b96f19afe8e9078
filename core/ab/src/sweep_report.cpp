#include "perspecta/ab/sweep_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "perspecta/ab/descriptive.hpp"
#include "perspecta/ab/run_metrics.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::ab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string fmt(double v) {
  if (!std::isfinite(v)) return "n/a";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.flush();
  if (!out) throw InvalidInput("cannot write '" + path.string() + "'");
}

}  // namespace

SweepReportFiles write_sweep_report(const std::string& ab_dir, const SweepIndex& index,
                                    const std::vector<std::pair<std::string, std::string>>& variant_folders,
                                    const std::string& title) {
  if (variant_folders.empty()) throw InvalidInput("sweep report of " + ab_dir + ": no variants");
  std::vector<RunMetrics> runs;
  std::set<std::string> final_names, frame_names;   // recorded by some value
  std::map<std::string, std::size_t> final_count, frame_count;   // by how many values
  for (const SweepRun& run : index.runs) {
    std::vector<std::pair<std::string, std::string>> dirs;
    for (const auto& [variant, folder] : variant_folders)
      dirs.emplace_back(variant, (fs::path(ab_dir) / run.folder / "variants" / folder).string());
    runs.push_back(load_run_directories(dirs));
    for (const auto& m : runs.back().final_metric_names()) final_names.insert(m), ++final_count[m];
    for (const auto& m : runs.back().metric_names()) frame_names.insert(m), ++frame_count[m];
  }
  std::ostringstream md;
  json values = json::array();
  md << "# " << title << "\n\n"
     << "The sweep changes source node `" << index.node << "` (`" << index.param
     << "`), so each value is its own recording of the sources, replayed into every variant. Each value's "
        "report pairs the variants by frame and tests the differences (docs/ab_report.md); across values the "
        "input differs, so the tables below only set the values side by side.\n\n"
     << "| value | frames | input identity | report |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < index.runs.size(); ++i) {
    const SweepRun& run = index.runs[i];
    const InputHashCheck h = check_input_hashes(runs[i]);
    md << "| `" << cell(run.name) << "` | " << h.frames << " | "
       << (h.identical ? "OK: identical in every variant" : "**WARNING: " + h.summary + "**") << " | [report](../"
       << run.folder << "/report/report.md) |\n";
    json v = {{"name", run.name},   {"value", run.value}, {"folder", run.folder},
              {"frames", h.frames}, {"inputs_identical", h.identical}};
    json finals = json::object(), frames = json::object();
    for (const auto& m : final_names)
      for (const auto& [variant, _] : variant_folders) {
        const auto& f = runs[i].variant(variant).final_metrics;
        const auto it = f.find(m);
        finals[m][variant] = number(it == f.end() ? NAN : it->second);
      }
    for (const auto& m : frame_names)
      for (const auto& [variant, _] : variant_folders) {
        const auto& s = runs[i].variant(variant).metrics;
        std::vector<double> x;
        if (const auto it = s.find(m); it != s.end())
          for (const auto& [frame, value] : it->second) x.push_back(value);
        const Descriptive d = describe(x);
        frames[m][variant] = {{"n", d.n}, {"mean", number(d.mean)}};
      }
    v["final_metrics"] = finals;
    v["metrics"] = frames;
    values.push_back(v);
  }
  const auto table = [&](const std::string& metric, bool final_metric) {
    const std::string unit = runs.front().unit_of(metric);
    md << "\n### `" << cell(metric) << "`" << (unit.empty() ? "" : " (" + unit + ")")
       << (final_metric ? ", whole run" : ", mean over the frames (n)") << "\n\n| value |";
    for (const auto& [variant, _] : variant_folders) md << " " << cell(variant) << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < variant_folders.size(); ++k) md << "---:|";
    md << "\n";
    for (std::size_t i = 0; i < index.runs.size(); ++i) {
      md << "| `" << cell(index.runs[i].value) << "` |";
      for (const auto& [variant, _] : variant_folders) {
        const json& c = values[i][final_metric ? "final_metrics" : "metrics"][metric][variant];
        if (final_metric) md << " " << (c.is_null() ? std::string("n/a") : fmt(c.get<double>())) << " |";
        else
          md << " " << (c["mean"].is_null() ? std::string("n/a") : fmt(c["mean"].get<double>())) << " ("
             << c["n"].get<std::size_t>() << ") |";
      }
      md << "\n";
    }
  };
  // Tables of the metrics every value recorded; the others (e.g. per-reference metrics named
  // after a value's data) are in report.json and in the values' own reports.
  std::size_t partial = 0;
  for (const auto& m : final_names)
    if (final_count[m] == index.runs.size()) table(m, true);
    else ++partial;
  for (const auto& m : frame_names)
    if (frame_count[m] == index.runs.size()) table(m, false);
    else ++partial;
  if (partial > 0)
    md << "\n" << partial << " metric" << (partial == 1 ? " was" : "s were")
       << " recorded by only some values: in report.json and in those values' reports.\n";
  json variants = json::array();
  for (const auto& [variant, _] : variant_folders) variants.push_back(variant);
  const json doc = {{"format", "perspecta.ab_sweep_report"}, {"version", 1},         {"title", title},
                    {"node", index.node},                    {"param", index.param}, {"variants", variants},
                    {"values", values}};
  const fs::path dir = fs::path(ab_dir) / "report";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InvalidInput("cannot create '" + dir.string() + "': " + ec.message());
  SweepReportFiles files{(dir / "report.md").string(), (dir / "report.json").string()};
  write_file(files.markdown, md.str());
  write_file(files.json, doc.dump(2) + "\n");
  return files;
}

}  // namespace perspecta::ab
