// The base of a source of recorded demonstrations (demos.csv, demos.lasa), a stream of one item
// (roles/source.hpp): on the first tick it emits the selected demonstrations (`demonstrations`:
// indices, in the order given; empty = all) and the others (`held_out`, e.g. for evaluation),
// then ends the stream.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "perspecta/messages/trajectory.hpp"
#include "perspecta/roles/source.hpp"

namespace perspecta::learning {

class DemonstrationSource : public Source {
 protected:
  // The stream's one item: the selected demonstrations and the others.
  bool produce(Context& c, std::int64_t index) override {
    if (index > 0) return false;
    std::set<std::size_t> chosen;
    for (double v : indices_) chosen.insert(std::size_t(v));
    TrajectorySet selected, held;
    selected.name = "demonstrations";
    held.name = "held_out";
    if (indices_.empty()) {
      selected.trajectories = all_;
    } else {
      for (double v : indices_) selected.trajectories.push_back(all_[std::size_t(v)]);   // in the order given
      for (std::size_t i = 0; i < all_.size(); ++i)
        if (!chosen.count(i)) held.trajectories.push_back(all_[i]);
    }
    c.emit("demonstrations", std::move(selected));
    c.emit("held_out", std::move(held));
    return true;
  }

  // From setup: the two outputs and the selection parameter.
  void declare_demonstrations(Spec& s, const char* selected_doc, const char* held_out_doc, const char* indices_doc) {
    s.output<TrajectorySet>("demonstrations", selected_doc);
    s.output<TrajectorySet>("held_out", held_out_doc);
    s.param(indices_, "demonstrations", indices_doc, std::vector<double>{}).range(0, 1e6);
  }

  // From open: every demonstration read from `source` (a file or folder, named in errors);
  // checks that each selected index is one of them.
  void set_demonstrations(Context& c, std::vector<Trajectory> all, const std::string& source) {
    all_ = std::move(all);
    restart_stream();
    for (double v : indices_) {
      const auto i = std::size_t(v);
      if (double(i) == v && i < all_.size()) continue;
      const std::string valid =
          all_.empty() ? "there are none" : "they are 0.." + std::to_string(all_.size() - 1);
      throw InvalidInput(c.node_name() + ": demonstrations: index " + ParamSpec::format(ParamValue(v)) +
                         " is not one of the demonstrations of " + source + " (" + valid + ")");
    }
  }

 private:
  std::vector<double> indices_;
  std::vector<Trajectory> all_;
};

}  // namespace perspecta::learning
