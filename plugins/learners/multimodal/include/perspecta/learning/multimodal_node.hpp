// learner.multimodal: the multi-modal front end as a node (thin adapter). Collects whole
// demonstrations, clusters them into modes, learns one model per mode, and emits at the end
// of the stream: `generalised` (the largest mode's trajectory), `modes` (every mode's),
// `reproductions` (one per trajectory on `starts`: reproduced from its first sample),
// `aligned` (the demonstrations used) and `metrics` (the number of modes found and the
// cut's mean silhouette, recorded by the runtime as whole-run metrics <node>.modes and
// <node>.silhouette). The modes and their members go to modes.yaml in the node's run folder.
#pragma once

#include <fstream>
#include <vector>

#include "perspecta/learning/multimodal_learner.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/trajectory.hpp"
#include "perspecta/node.hpp"

namespace perspecta {

class MultimodalLearner : public Node {
 public:
  static constexpr const char* kRole = "learner";

  void setup(Spec& s) override {
    s.describe(
        "Multi-modal front end: demonstrations clustered into modes (average-linkage on DTW distances, cut at the "
        "best mean silhouette if >= min_silhouette), one model per mode (dtw_mean, gmr or promp); reproduction from a "
        "start picks the mode starting nearest and, for promp with start_sigma > 0, conditions it on the start.");
    s.optional_input<Trajectory>("demonstration", "one whole demonstration");
    s.optional_input<TrajectorySet>("demonstrations", "several whole demonstrations");
    s.optional_input<TrajectorySet>("starts", "trajectories whose first samples are start positions to reproduce from");
    s.output<Trajectory>("generalised", "the largest mode's generalised trajectory (end of stream)");
    s.output<TrajectorySet>("modes", "every mode's generalised trajectory, largest first (end of stream)");
    s.output<TrajectorySet>("reproductions", "one trajectory per start on 'starts' (end of stream)");
    s.output<TrajectorySet>("aligned", "the demonstrations as used for learning (end of stream)");
    s.output<Metrics>("metrics", "modes (the number of modes found) and silhouette (the cut's mean silhouette; NaN "
                                 "for one mode) at the end of the stream");
    // Bound in place into the learner's options (their defaults are MultimodalOptions' and its parts').
    learning::MultimodalOptions& o = options_;
    const learning::MultimodalOptions d;
    s.param(o.model, "model", "the model learned per mode", d.model,
            {{learning::ModeModel::dtw_mean, "dtw_mean"},
             {learning::ModeModel::gmr, "gmr"},
             {learning::ModeModel::promp, "promp"}});
    s.param(o.modes.min_silhouette, "min_silhouette",
            "split into modes only if the best cut's mean silhouette reaches this", d.modes.min_silhouette)
        .range(0.01, 1);
    s.param(o.modes.max_modes, "max_modes", "most modes (1: a single model)", d.modes.max_modes).range(1, 100);
    s.param(o.start_sigma, "start_sigma",
            "promp: condition on the start with this standard deviation (column units; 0: the mode's mean)",
            d.start_sigma)
        .range(0, 1e6);
    s.param(o.shift_to_start, "shift_to_start",
            "reproductions not conditioned on the start (dtw_mean, gmr, promp with start_sigma 0): move the mode's "
            "trajectory to the start, the offset fading linearly to 0 at its end (false: the mode as learned)",
            d.shift_to_start);
    s.param(o.gmr.gmm.components, "components", "gmr: Gaussian components per mode", d.gmr.gmm.components)
        .range(1, 200);
    s.param(o.promp.basis, "basis", "promp: basis functions", d.promp.basis).range(2, 1000);
    // One band for the clustering and both models (options()).
    s.param(o.modes.dtw_band, "dtw_band", "Sakoe-Chiba band as a fraction of the longer sequence (-1: none)",
            d.modes.dtw_band)
        .range(-1, 1);
  }

  // The options the learner runs with (at the end of the stream, without the angle columns the
  // demonstrations name): what the parameters bound, dtw_band shared by the modes, gmr and promp.
  learning::MultimodalOptions options() const {
    learning::MultimodalOptions o = options_;
    o.gmr.dtw_band = o.modes.dtw_band;
    o.promp.dtw_band = o.modes.dtw_band;
    return o;
  }

  void open(Context& c) override { modes_file_ = c.output_dir() / "modes.yaml"; }

  void process(Context& c) override {
    if (auto d = c.get_if<Trajectory>("demonstration")) demos_.push_back(*d);
    if (auto ds = c.get_if<TrajectorySet>("demonstrations"))
      for (const auto& d : ds->trajectories) demos_.push_back(d);
    if (auto st = c.get_if<TrajectorySet>("starts"))
      for (const auto& t : st->trajectories) starts_.push_back(t);
  }

  void finish(Context& c) override {
    if (demos_.empty()) throw InvalidInput(c.node_name() + ": no demonstration reached the learner");
    const std::vector<std::string> dims = demos_.front().dims;
    learning::MultimodalOptions o = options();
    o.angle_columns = learning::angle_columns(dims);
    const learning::MultimodalResult r = learning::learn_multimodal(learning::to_demonstrations(demos_), o);
    TrajectorySet modes, reproductions, used;
    modes.name = "modes";
    for (const auto& g : r.generalised) modes.trajectories.push_back(learning::to_trajectory(g, dims));
    reproductions.name = "reproductions";
    for (const auto& s : starts_) {
      if (s.samples.rows() == 0 || s.dims != dims)
        throw InvalidInput(c.node_name() + ": start trajectory '" + s.name + "' is empty or has other columns");
      Trajectory t = learning::to_trajectory(learning::reproduce_from_start(r, o, s.samples.row(0)), dims);
      t.name = "from the start of " + s.name;
      reproductions.trajectories.push_back(std::move(t));
    }
    used.name = "demonstrations";
    used.trajectories = demos_;
    write_modes(r);
    c.emit("generalised", modes.trajectories.front());
    c.emit("modes", std::move(modes));
    c.emit("reproductions", std::move(reproductions));
    c.emit("aligned", std::move(used));
    Metrics m;
    m.set("modes", double(r.generalised.size()));
    m.set("silhouette", r.modes.silhouette);
    c.emit("metrics", std::move(m));
  }

 private:
  void write_modes(const learning::MultimodalResult& r) const {
    std::ofstream out(modes_file_);
    if (!out) throw RuntimeFailure(modes_file_.string() + ": cannot write");
    out << "modes:\n";
    for (const auto& m : r.modes.members) {
      out << "  - members: [";
      for (std::size_t i = 0; i < m.size(); ++i)
        out << (i ? ", " : "") << '"' << demos_[std::size_t(m[i])].name << '"';
      out << "]\n";
    }
    out << "silhouette: " << r.modes.silhouette << "\n";
    out << "merge_distances: [";
    for (std::size_t i = 0; i < r.modes.merge_distances.size(); ++i)
      out << (i ? ", " : "") << r.modes.merge_distances[i];
    out << "]\n";
  }

  learning::MultimodalOptions options_;   // the parameters, bound in place (their defaults are the struct's)
  std::vector<Trajectory> demos_, starts_;
  std::filesystem::path modes_file_;
};

}  // namespace perspecta
