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

 private:
  std::string name_ = "generalised", format_ = "csv", plot_mode_ = "auto", x_column_, y_column_, unit_ = "m", title_;
  bool plot_ = true, write_demos_ = false;
  int width_ = 900, height_ = 700;
  std::shared_ptr<const Trajectory> result_, baseline_, truth_;
  std::shared_ptr<const TrajectorySet> demos_, references_;
  std::vector<std::string> written_;
  std::filesystem::path folder_;
};

}  // namespace perspecta::sinks
