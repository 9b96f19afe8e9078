#include "perspecta/sinks/trajectory_sink.hpp"

#include <algorithm>
#include <cstdio>

#include "perspecta/sinks/trajectory_plot.hpp"

namespace perspecta::sinks {

void TrajectorySink::setup(Spec& s) {
  s.describe(
      "Writes the generalised trajectory (CSV: t and one column per dimension, or YAML) and a PNG plot of it over the "
      "demonstrations (thin grey), held-out references (dashed) and a baseline into its folder at the end.");
  s.optional_input<Trajectory>("trajectory", "the trajectory to write (e.g. a learner's `generalised`)");
  s.optional_input<TrajectorySet>("demonstrations", "demonstrations to plot underneath (e.g. a learner's `aligned`)");
  s.optional_input<TrajectorySet>("reference", "references to plot dashed (e.g. held-out demonstrations)");
  s.optional_input<Trajectory>("reference_trajectory", "one reference to plot dashed (e.g. the true trajectory)");
  s.optional_input<Trajectory>("baseline", "a second trajectory to compare (e.g. learner.dtw_mean)");
  declare_output_folder(s);
  // The sink's own parameters (their defaults are these declarations) ...
  s.param(name_, "name", "file stem of the written files", "generalised");
  s.param(format_, "format", "trajectory file format", "csv").choices({"csv", "yaml", "both"});
  s.param(plot_, "plot", "write <name>.png", true);
  // ... and the plot's, bound into its options (their defaults are TrajectoryPlotOptions').
  TrajectoryPlotOptions& o = plot_options_;
  const TrajectoryPlotOptions d;
  s.param(o.mode, "plot_mode", "path: a column against another; time: every column against time", d.mode)
      .choices({"auto", "path", "time"});
  s.param(x_column_, "x_column", "path plot: horizontal column (default the first)", "");
  s.param(y_column_, "y_column", "path plot: vertical column (default the second)", "");
  s.param(o.unit, "unit", "unit of the plotted positions", d.unit).choices({"m", "cm", "mm"});
  s.param(title_, "title", "plot title", "");
  s.param(o.width, "width", "plot width in pixels", d.width).range(200, 8000);
  s.param(o.height, "height", "plot height in pixels", d.height).range(200, 8000);
  s.param(write_demos_, "write_demonstrations",
          "also write every demonstration as demonstrations/<index>.csv (readable by demos.csv)", false);
}

void TrajectorySink::open(Context& c) { folder_ = output_folder(c); }

TrajectoryPlotOptions TrajectorySink::options() const {
  TrajectoryPlotOptions o = plot_options_;
  o.unit_scale = o.unit == "mm" ? 1000.0 : o.unit == "cm" ? 100.0 : 1.0;
  return o;
}

void TrajectorySink::process(Context& c) {
  if (auto t = c.get_if<Trajectory>("trajectory")) result_ = t;
  if (auto d = c.get_if<TrajectorySet>("demonstrations")) demos_ = d;
  if (auto r = c.get_if<TrajectorySet>("reference")) references_ = r;
  if (auto r = c.get_if<Trajectory>("reference_trajectory")) truth_ = r;
  if (auto b = c.get_if<Trajectory>("baseline")) baseline_ = b;
}

void TrajectorySink::finish(Context& c) {
  written_.clear();
  if (!result_)
    throw InvalidInput(c.node_name() +
                       ": no trajectory reached the sink (connect `trajectory` to a learner's "
                       "`generalised` output)");
  const std::filesystem::path& dir = folder_;
  if (format_ == "csv" || format_ == "both") {
    write_trajectory_csv(dir / (name_ + ".csv"), *result_);
    written_.push_back((dir / (name_ + ".csv")).string());
  }
  if (format_ == "yaml" || format_ == "both") {
    write_trajectory_yaml(dir / (name_ + ".yaml"), *result_);
    written_.push_back((dir / (name_ + ".yaml")).string());
  }
  if (write_demos_ && demos_) {
    std::filesystem::create_directories(dir / "demonstrations");
    for (std::size_t i = 0; i < demos_->trajectories.size(); ++i) {
      char stem[32];
      std::snprintf(stem, sizeof stem, "%03zu.csv", i);
      write_trajectory_csv(dir / "demonstrations" / stem, demos_->trajectories[i]);
      written_.push_back((dir / "demonstrations" / stem).string());
    }
  }
  if (!plot_) return;
  TrajectoryPlotData d;
  if (demos_) d.demonstrations = demos_->trajectories;
  if (references_) d.references = references_->trajectories;
  if (truth_) d.references.push_back(*truth_);
  if (baseline_) d.others.emplace_back(baseline_->name.empty() ? "baseline" : baseline_->name, *baseline_);
  d.result = *result_;
  TrajectoryPlotOptions o = options();
  o.title = title_.empty() ? c.node_name() : title_;
  if (truth_ && !references_) o.reference_label = truth_->name.empty() ? "reference" : truth_->name;
  auto column = [&](const std::string& name, int fallback) {
    if (name.empty()) return fallback;
    auto it = std::find(result_->dims.begin(), result_->dims.end(), name);
    if (it == result_->dims.end())
      throw InvalidInput(c.node_name() + ": plot column '" + name + "' is not a column of the trajectory");
    return int(it - result_->dims.begin());
  };
  o.x_column = column(x_column_, 0);
  o.y_column = column(y_column_, 1);
  write_png(dir / (name_ + ".png"), render_trajectory_plot(d, o));
  written_.push_back((dir / (name_ + ".png")).string());
}

}  // namespace perspecta::sinks
