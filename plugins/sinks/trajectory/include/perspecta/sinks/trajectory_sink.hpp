// sink.trajectory: writes the generalised trajectory (CSV and/or YAML) and a PNG plot of
// it over the demonstrations into the node's run folder at the end of the stream.
//
// Every input is optional so that demonstrations emitted on the first tick are kept
// until the generalised trajectory arrives (a learner emits it in the finish tick).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "perspecta/messages/trajectory.hpp"
#include "perspecta/roles/sink.hpp"
#include "perspecta/sinks/trajectory_plot.hpp"

namespace perspecta::sinks {

class TrajectorySink : public Sink {
 public:

  void setup(Spec& s) override;
  // Resolves (creates) the output folder, so that a bad `path` fails before the first tick.
  void open(Context& c) override;
  void process(Context& c) override;
  void finish(Context& c) override;

  // Files written by the last finish() (for tests and the run report).
  const std::vector<std::string>& written() const { return written_; }
  // The plot's options as bound (plot_mode, unit, width, height), before finish() adds the
  // title and the columns the trajectory names.
  TrajectoryPlotOptions options() const;

 private:
  // The parameters, bound in setup: the sink's own (their defaults are the declarations) and
  // the plot's (their defaults are TrajectoryPlotOptions').
  std::string name_, format_, x_column_, y_column_, title_;
  bool plot_{}, write_demos_{};
  TrajectoryPlotOptions plot_options_;
  std::shared_ptr<const Trajectory> result_, baseline_, truth_;
  std::shared_ptr<const TrajectorySet> demos_, references_;
  std::vector<std::string> written_;
  std::filesystem::path folder_;
};

}  // namespace perspecta::sinks
