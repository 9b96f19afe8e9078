// Defaults declared once, by behaviour (issue 14, step 3): for each kind whose parameters bind
// straight into its algorithm's options struct, the default `perspecta describe` shows for
// every parameter must be the value the algorithm runs with, read through the node's
// options() accessor after binding nothing. A node that copies members into its options (and
// so can declare one default and run another) fails here: a planted one shows it.
#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>

#include <functional>
#include <set>

#include "described_defaults.hpp"
#include "perspecta/core/describe.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "perspecta/learning/gmr_node.hpp"
#include "perspecta/learning/hmm_keypoints_node.hpp"
#include "perspecta/learning/promp_node.hpp"
#include "perspecta/host/node_instance.hpp"
#include "perspecta/pose/rgbd_object_pose_node.hpp"
#include "perspecta/sensors/icl_nuim_player.hpp"
#include "perspecta/sensors/rosbag2_player.hpp"
#include "perspecta/sensors/tum_rgbd_player.hpp"
#include "perspecta/tracking/template_tracker_node.hpp"
#ifdef PERSPECTA_TEST_OPENNI2
#include "perspecta/sensors/openni2_driver.hpp"
#endif

namespace {

using namespace perspecta;
using RunsWith = std::map<std::string, ParamValue>;

// A node of the kind's class, with every parameter at its default (required ones missing).
template <class N>
std::unique_ptr<NodeInstance> bound_with_defaults(N*& node) {
  node = new N();
  auto inst = std::make_unique<NodeInstance>(std::unique_ptr<Node, NodeInstance::Deleter>(node, [](Node* n) { delete n; }),
                                             "node");
  inst->assign(ParamBinder(inst->spec()).bind());
  return inst;
}

// Every described default is what the algorithm runs with, or a parameter the node keeps
// itself (`own`: not an option of the algorithm); every value read names a parameter.
void expect_runs_with_described(const std::string& kind, const std::map<std::string, std::string>& described,
                                const RunsWith& runs_with, const std::set<std::string>& own) {
  SCOPED_TRACE(kind);
  for (const auto& [name, text] : described) {
    if (own.count(name)) continue;
    auto it = runs_with.find(name);
    if (it == runs_with.end()) {
      ADD_FAILURE() << name << ": described default '" << text
                    << "' is not read from the algorithm's options (add it, or list it as the node's own)";
      continue;
    }
    EXPECT_EQ(ParamSpec::format(it->second), text)
        << name << ": described default '" << text << "', the algorithm runs with " << ParamSpec::format(it->second);
  }
  for (const auto& [name, v] : runs_with)
    EXPECT_TRUE(described.count(name)) << name << ": read from the options but not a described parameter";
}

ParamValue list(const std::vector<double>& v) { return ParamValue(v); }
ParamValue integer(int v) { return ParamValue(std::int64_t(v)); }

struct Case {
  std::string kind;
  std::function<RunsWith()> runs_with;   // binds a fresh node with no parameters and reads its options
  std::set<std::string> own;
};

const std::set<std::string> kPlayerParams = {"intrinsics", "fps", "mount_height_m", "mount_tilt_deg",
                                             "mount_forward_m", "first_frame", "max_frames", "sequence",
                                             "cloud_stride"};

std::set<std::string> with(std::set<std::string> a, const std::set<std::string>& b) {
  a.insert(b.begin(), b.end());
  return a;
}

std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"pose.rgbd_object",
               [] {
                 pose::RgbdObjectPoseNode* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return RunsWith{{"zetas", list(o.zetas)},
                                 {"gaussian_sigma_px", o.gaussian_sigma_px},
                                 {"delta_near_m", o.delta_near_m},
                                 {"delta_far_m", o.delta_far_m},
                                 {"mask_margin", o.mask_margin},
                                 {"skip_outside_mask", o.skip_outside_mask},
                                 {"axis", std::string(o.axis == pose::PoseAxis::image ? "image" : "surface")}};
               },
               {}});
  const auto tracker = [](auto* n, bool weighted) {
    const tracking::TemplateTrackerOptions& o = n->options();
    RunsWith r{{"theta", o.theta},
               {"min_score", o.min_score},
               {"subpixel", o.subpixel},
               {"follow_marker", o.follow_marker},
               {"marker_search_px", integer(o.marker_search_px)}};
    if (weighted) {
      r["delta_near_m"] = o.delta_near_m;
      r["delta_far_m"] = o.delta_far_m;
      r["min_mask_fraction"] = o.min_mask_fraction;
    }
    return r;
  };
  c.push_back({"tracker.weighted_template",
               [tracker] {
                 tracking::WeightedTemplateTrackerNode* n;
                 auto inst = bound_with_defaults(n);
                 return tracker(n, true);
               },
               {"init_rect", "init_point"}});
  c.push_back({"tracker.template",
               [tracker] {
                 tracking::UnweightedTemplateTrackerNode* n;
                 auto inst = bound_with_defaults(n);
                 return tracker(n, false);
               },
               {"init_rect", "init_point"}});
  c.push_back({"learner.hmm_keypoints",
               [] {
                 HmmKeypointLearner* n;
                 auto inst = bound_with_defaults(n);
                 const learning::LearnerOptions& o = n->options();
                 return RunsWith{
                     {"codebook_size", integer(o.lbg.codebook_size)},
                     {"split_epsilon", o.lbg.split_epsilon},
                     {"lbg_tolerance", o.lbg.tolerance},
                     {"states", integer(o.states)},
                     {"min_states", integer(o.min_states)},
                     {"max_states", integer(o.max_states)},
                     {"max_jump", integer(o.max_jump)},
                     {"keypoint_position_change", o.keypoints.position_change},
                     {"keypoint_velocity_change", o.keypoints.velocity_change},
                     {"keypoint_extremum_change", o.keypoints.extremum_change},
                     {"keypoint_smoothing", integer(o.keypoints.smoothing)},
                     {"keypoint_min_spacing", integer(o.keypoints.min_spacing)},
                     {"velocity_window", integer(o.observations.velocity_window)},
                     {"velocity_weight", o.observations.velocity_weight},
                     {"baum_welch_iterations", integer(o.baum_welch.max_iterations)},
                     {"baum_welch_tolerance", o.baum_welch.tolerance},
                     {"emission_pseudocount", o.baum_welch.emission_pseudocount},
                     {"transition_pseudocount", o.baum_welch.transition_pseudocount},
                     {"dtw_band", o.dtw_band},
                     {"smoothing", o.spline.p},
                     {"weighting", std::string(o.weighting == learning::KeypointWeighting::uniform ? "uniform"
                                                                                                  : "inverse_variance")},
                     {"output_samples", integer(o.output_samples)}};
               },
               // Settled per demonstration set, or files: the node's own.
               {"angle_columns", "model_file", "save_model"}});
  // learner.gmr and learner.promp: the phase parameters (learning/phase_params.hpp) too.
  const auto phase = [](const auto& o, RunsWith r) {
    r["alignment"] = std::string(o.alignment == learning::PhaseMethod::dtw_to_medoid ? "dtw_to_medoid" : "time_normalised");
    r["dtw_band"] = o.dtw_band;
    r["output_samples"] = integer(o.output_samples);
    return r;
  };
  c.push_back({"learner.gmr",
               [phase] {
                 GmrLearner* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return phase(o, {{"components", integer(o.gmm.components)},
                                  {"em_iterations", integer(o.gmm.max_iterations)},
                                  {"ridge", o.gmm.ridge}});
               },
               {}});
  c.push_back({"learner.promp",
               [phase] {
                 PrompLearner* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return phase(o, {{"basis", integer(o.basis)},
                                  {"width", o.width},
                                  {"ridge", o.ridge},
                                  {"weight_prior", o.weight_prior}});
               },
               {}});
  c.push_back({"sensor.tum_rgbd",
               [] {
                 sensors::TumRgbdPlayer* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return RunsWith{{"max_difference_s", o.max_difference_s},
                                 {"depth_scale", o.depth_scale},
                                 {"groundtruth", o.use_groundtruth},
                                 {"groundtruth_max_gap_s", o.groundtruth_max_gap_s}};
               },
               with(kPlayerParams, {"folder"})});
  c.push_back({"sensor.icl_nuim",
               [] {
                 sensors::IclNuimPlayer* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return RunsWith{{"depth_scale", o.depth_scale}, {"trajectory", o.trajectory}};
               },
               with(kPlayerParams, {"folder"})});
  c.push_back({"sensor.rosbag2",
               [] {
                 sensors::Rosbag2Player* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return RunsWith{{"rgb_topic", o.rgb_topic},
                                 {"depth_topic", o.depth_topic},
                                 {"camera_info_topic", o.camera_info_topic},
                                 {"tf_topic", o.tf_topic},
                                 {"tf_static_topic", o.tf_static_topic},
                                 {"robot_frame", o.robot_frame},
                                 {"camera_frame", o.camera_frame},
                                 {"camera_frame_is_optical", o.camera_frame_is_optical},
                                 {"world_frame", o.world_frame},
                                 {"max_difference_s", o.max_difference_s},
                                 {"depth_scale_m", o.depth_scale_m}};
               },
               {"bag", "max_frames", "sequence", "cloud_stride"}});
#ifdef PERSPECTA_TEST_OPENNI2
  c.push_back({"sensor.openni2",
               [] {
                 sensors::OpenNI2Driver* n;
                 auto inst = bound_with_defaults(n);
                 const auto& o = n->options();
                 return RunsWith{{"uri", o.uri},
                                 {"oni_file", o.oni_file},
                                 {"color", o.color},
                                 {"registration", o.registration},
                                 {"fps", integer(o.fps)},
                                 {"timeout_ms", integer(o.timeout_ms)},
                                 {"intrinsics", list(o.intrinsics)}};
               },
               {"resolution", "mount_height_m", "mount_tilt_deg", "mount_forward_m", "max_frames", "sequence",
                "cloud_stride"}});
#endif
  return c;
}

TEST(DefaultsByBehaviour, EachConvertedKindRunsWithItsDescribedDefaults) {
  core::PluginRegistry registry;
  for (const auto& p : core::PluginRegistry::default_search_path()) registry.add_path(p);
  for (const auto& c : cases()) {
    ASSERT_TRUE(registry.has(c.kind)) << c.kind << " was not built";
    expect_runs_with_described(c.kind, perspecta_test::described_defaults(core::describe_text(registry, c.kind)),
                               c.runs_with(), c.own);
  }
}

// The bug this test is for, planted: the declared default (5) reaches the member, but the
// node runs its algorithm with options it never copied the member into (10).
struct PlantedOptions {
  int min_spacing = 10;
};
class PlantedNode : public Node {
 public:
  void setup(Spec& s) override { s.param(spacing_, "keypoint_min_spacing", "minimum spacing", 5); }
  void process(Context&) override {}
  PlantedOptions options() const { return PlantedOptions{}; }   // forgot: o.min_spacing = spacing_
  int spacing_ = 10;
};

TEST(DefaultsByBehaviour, APlantedDisagreementFails) {
  PlantedNode* n;
  auto inst = bound_with_defaults(n);
  // As `describe` shows it: ParamSpec::format of the declared default.
  std::map<std::string, std::string> described;
  for (const auto& p : inst->spec().params()) described[p.name()] = ParamSpec::format(*p.default_value());
  const RunsWith runs_with{{"keypoint_min_spacing", integer(n->options().min_spacing)}};
  EXPECT_NONFATAL_FAILURE(expect_runs_with_described("test.planted", described, runs_with, {}),
                          "keypoint_min_spacing: described default '5', the algorithm runs with 10");
}

}  // namespace
