// Plots of trajectories (demonstrations thin grey, held-out references dashed, a baseline
// and the generalised trajectory thick in colour) with axes, ticks, labels and a legend;
// and CSV / YAML writers for one trajectory. OpenCV stays inside the .cpp.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/image.hpp"
#include "perspecta/messages/trajectory.hpp"
#include "perspecta/sinks/png_writer.hpp"   // write_png, for the plots rendered here

namespace perspecta::sinks {

struct TrajectoryPlotOptions {
  std::string title;
  int width = 900, height = 700;
  // "path": column y_column against column x_column, equal scales (a 2-D shape);
  // "time": every column against time, one panel each; "auto": path for 2 columns, else time.
  std::string mode = "auto";
  int x_column = 0, y_column = 1;
  double unit_scale = 1.0;  // plotted value = value * unit_scale (1000: metres to mm)
  std::string unit = "m";   // shown in the axis labels
  std::string demonstration_label = "demonstrations";
  std::string reference_label = "held out";
  std::string result_label = "generalised";
};

struct TrajectoryPlotData {
  std::vector<Trajectory> demonstrations;                  // thin grey
  std::vector<Trajectory> references;                      // thin dashed blue (held-out demonstrations, truth)
  std::vector<std::pair<std::string, Trajectory>> others;  // thick, distinct colours (baselines)
  Trajectory result;                                       // thick red, drawn last; may be empty
};

// Throws InvalidInput when there is nothing to plot or a column does not exist.
ColorImage render_trajectory_plot(const TrajectoryPlotData& data, const TrajectoryPlotOptions& options);

// "t,<dims...>" header, one row per sample, 17 significant digits (demos.csv reads it back).
void write_trajectory_csv(const std::filesystem::path& file, const Trajectory& t);
// {name, dims, t: [...], samples: [[...], ...]}.
void write_trajectory_yaml(const std::filesystem::path& file, const Trajectory& t);

}  // namespace perspecta::sinks
