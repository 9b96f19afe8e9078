// Defaults declared once, by behaviour (issue 14, step 3): for each kind whose parameters bind
// straight into its algorithm's options struct, the default `perspecta describe` shows for
// every parameter must be the value the algorithm runs with, read through the node's
// options() accessor after binding nothing. A node that copies members into its options (and
// so can declare one default and run another) fails here: a planted one shows it.
#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>

#include <functional>
#include <iostream>
#include <set>

#include "described_defaults.hpp"
#include "perspecta/core/describe.hpp"
#include "perspecta/core/plugin_registry.hpp"
#include "perspecta/calibration/floor_extrinsics.hpp"
#include "perspecta/eval/perception_eval.hpp"
#include "perspecta/eval/sides_eval.hpp"
#include "perspecta/eval/visibility_eval.hpp"
#include "perspecta/head_pose/normalise_node.hpp"
#include "perspecta/head_pose/smooth_node.hpp"
#include "perspecta/host/node_instance.hpp"
#include "perspecta/learning/csv_source.hpp"
#include "perspecta/learning/gmr_node.hpp"
#include "perspecta/learning/hmm_keypoints_node.hpp"
#include "perspecta/learning/multimodal_node.hpp"
#include "perspecta/learning/promp_node.hpp"
#include "perspecta/head_pose/forest_node.hpp"
#include "perspecta/mapping/cloud_map.hpp"
#include "perspecta/objects/tabletop.hpp"
#include "perspecta/occlusion/field_of_view_tracer.hpp"
#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#ifdef PERSPECTA_TEST_OCTOMAP
#include "perspecta/occlusion/octomap_tracer.hpp"
#endif
#include "perspecta/perspective/mental_rotation.hpp"
#include "perspecta/pose/rgbd_object_pose_node.hpp"
#include "perspecta/sensors/biwi_player.hpp"
#include "perspecta/sensors/icl_nuim_player.hpp"
#include "perspecta/sensors/pcd_player.hpp"
#include "perspecta/sensors/reproject_node.hpp"
#include "perspecta/sensors/rosbag2_player.hpp"
#include "perspecta/sensors/synthetic_demo_source.hpp"
#include "perspecta/sensors/tum_rgbd_player.hpp"
#include "perspecta/sinks/foxglove_sink.hpp"
#include "perspecta/sinks/images_sink.hpp"
#include "perspecta/synthetic/synthetic_world_node.hpp"
#include "perspecta/sinks/trajectory_sink.hpp"
#include "perspecta/tracking/template_tracker_node.hpp"
#ifdef PERSPECTA_TEST_OPENCV_TRACKER
#include "perspecta/tracking/opencv_tracker.hpp"
#endif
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

// The occlusion role's shared rules (declare_trace_params) as a tracer runs with them.
RunsWith trace_rules(const TraceParams& t) {
  return RunsWith{{"delta_m", t.delta_m},
                  {"head_clearance_m", t.head_clearance_m},
                  {"use_target_radius", t.use_target_radius},
                  {"target_margin_m", t.target_margin_m},
                  {"support_layer_m", t.support_layer_m}};
}

// A grid tracer's options (the rules and the grid's leaf and range) as it runs with them.
RunsWith grid_rules(const occlusion::GridTraceOptions& o) {
  RunsWith r = trace_rules(o.trace);
  r.insert({{"leaf_m", o.leaf_m}, {"max_range_m", o.max_range_m}});
  return r;
}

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
  c.push_back({"head_pose.normalise",
               [] {
                 head_pose::NormaliseNode* n;
                 auto inst = bound_with_defaults(n);
                 const head_pose::NormaliserParams o = n->options();
                 // The virtual camera is made from virtual_focal_px and virtual_size, centred.
                 EXPECT_EQ(o.virtual_K.fy, o.virtual_K.fx);
                 EXPECT_EQ(o.virtual_K.cx, o.virtual_K.width * 0.5);
                 EXPECT_EQ(o.virtual_K.cy, o.virtual_K.height * 0.5);
                 return RunsWith{
                     {"mode", std::string(o.mode == head_pose::NormaliseMode::skeleton ? "skeleton" : "robot_frame")},
                     {"anchor", std::string(o.anchor == head_pose::AnchorMode::fixed    ? "fixed"
                                            : o.anchor == head_pose::AnchorMode::coarse ? "coarse"
                                                                                        : "head_tops")},
                     {"axis", std::string(o.axis == head_pose::ViewAxis::line_of_sight ? "line_of_sight" : "robot_x")},
                     {"distance_m", o.distance_m},
                     {"origin_R_m", list({o.origin_R.x(), o.origin_R.y(), o.origin_R.z()})},
                     {"crop_radius_m", o.crop_radius_m},
                     {"accept_radius_m", o.accept_radius_m},
                     {"min_head_height_m", o.min_head_height_m},
                     {"max_head_height_m", o.max_head_height_m},
                     {"max_range_m", o.max_range_m},
                     {"max_anchors", integer(o.max_anchors)},
                     {"virtual_focal_px", o.virtual_K.fx},
                     {"virtual_size", list({double(o.virtual_K.width), double(o.virtual_K.height)})},
                     {"fill_holes_px", integer(o.splat.fill_holes_px)}};
               },
               // The wrapped estimator and its parameters: the node's own.
               {"inner", "inner_params"}});
  c.push_back({"sensor.reproject",
               [] {
                 sensors::ReprojectNode* n;
                 auto inst = bound_with_defaults(n);
                 const sensors::VirtualCameraParams& o = n->options();
                 const Intrinsics& K = o.intrinsics;
                 return RunsWith{{"distance_m", o.distance_m},
                                 {"height_m", o.height_m},
                                 {"pitch_deg", o.pitch_deg},
                                 {"intrinsics", list({K.fx, K.fy, K.cx, K.cy})},
                                 {"width", integer(K.width)},
                                 {"height", integer(K.height)}};
               },
               {}});
  c.push_back({"occlusion.surface_march",
               [] {
                 occlusion::SurfaceMarchTracer* n;
                 auto inst = bound_with_defaults(n);
                 const occlusion::SurfaceMarchTracerOptions& o = n->options();
                 RunsWith r = trace_rules(o.trace);
                 r.insert({{"pixel_mrad", o.pixel_mrad},
                           {"half_fov_h_deg", o.half_fov_h_deg},
                           {"half_fov_v_deg", o.half_fov_v_deg},
                           {"tau_const_m", o.march.tau_const_m},
                           {"tau_quad_per_m", o.march.tau_quad_per_m},
                           {"jump_const_m", o.march.jump_const_m},
                           {"jump_quad_per_m", o.march.jump_quad_per_m},
                           {"unknown_min_m", o.march.unknown_min_m},
                           {"smooth_radius_px", integer(o.march.smooth_radius_px)},
                           {"thickness_m", o.march.thickness_m},
                           {"body_radius_m", o.body_radius_m},
                           {"head_back_angle_deg", o.head_back_angle_deg}});
                 return r;
               },
               {}});
  c.push_back({"occlusion.voxel_traversal",
               [] {
                 occlusion::VoxelTraversalTracer* n;
                 auto inst = bound_with_defaults(n);
                 return grid_rules(n->options());
               },
               {}});
  c.push_back({"occlusion.field_of_view",
               [] {
                 occlusion::FieldOfViewTracer* n;
                 auto inst = bound_with_defaults(n);
                 const occlusion::FieldOfViewTracerOptions o = n->options();
                 RunsWith r = grid_rules(o.grid);
                 r.insert({{"horizontal_fov_deg", o.fov.horizontal_fov_deg},
                           {"vertical_up_deg", o.fov.vertical_up_deg},
                           {"vertical_down_deg", o.fov.vertical_down_deg}});
                 return r;
               },
               {}});
#ifdef PERSPECTA_TEST_OCTOMAP
  c.push_back({"occlusion.octomap",
               [] {
                 occlusion::OctomapTracer* n;
                 auto inst = bound_with_defaults(n);
                 return grid_rules(n->options());
               },
               {}});
#endif
  c.push_back({"head_pose.forest",
               [] {
                 head_pose::ForestHeadPoseNode* n;
                 auto inst = bound_with_defaults(n);
                 const head_pose::EstimatorParams& o = n->options();
                 return RunsWith{{"stride", integer(o.stride)},
                                 {"max_variance", o.max_variance},
                                 {"prob_threshold", o.prob_threshold},
                                 {"larger_radius_ratio", o.larger_radius_ratio},
                                 {"smaller_radius_ratio", o.smaller_radius_ratio},
                                 {"head_threshold", o.head_threshold},
                                 {"max_distance_m", o.max_distance_m},
                                 {"suppress_duplicates", o.suppress_duplicates},
                                 {"angle_weight_floor_deg", o.angle_weight_floor_deg},
                                 {"max_angle_spread_deg", o.max_angle_spread_deg},
                                 {"angle_mode_radius_deg", o.angle_mode_radius_deg},
                                 {"calibrate", o.calibrate}};
               },
               // Which forest, how many of its trees, where the nose is: what the node loads at open.
               {"forest", "trees", "nose_offset_m"}});
  c.push_back({"mapping.cloud_map",
               [] {
                 mapping::CloudMapNode* n;
                 auto inst = bound_with_defaults(n);
                 const mapping::CloudMapParams o = n->options();
                 return RunsWith{{"leaf_m", o.leaf_m},
                                 {"max_points", integer(int(o.max_points))},
                                 {"max_range_m", o.max_range_m},
                                 {"icp", o.icp},
                                 {"icp_max_distance_m", o.icp_max_distance_m},
                                 {"icp_iterations", integer(o.icp_iterations)},
                                 {"icp_leaf_m", o.icp_leaf_m},
                                 {"icp_range_m", o.icp_range_m}};
               },
               // What the node emits (the map's frame, its colours): the node's own.
               {"output_frame", "colors"}});
  c.push_back({"objects.tabletop",
               [] {
                 objects::TabletopNode* n;
                 auto inst = bound_with_defaults(n);
                 const objects::DetectorOptions& o = n->options();
                 const objects::TabletopOptions& g = o.segment;
                 return RunsWith{{"track", o.track},
                                 {"track_gate_m", o.tracking.gate_m},
                                 {"track_reentry_m", o.tracking.reentry_m},
                                 {"remember_frames", integer(o.tracking.remember_frames)},
                                 {"keep_unknown", o.keep_unknown},
                                 {"ignore_labels", o.ignore_labels},
                                 {"table_z_min_m", g.table_z_min_m},
                                 {"table_z_max_m", g.table_z_max_m},
                                 {"max_range_m", g.max_range_m},
                                 {"min_table_width_m", g.min_table_width_m},
                                 {"outline_margin_m", g.outline_margin_m},
                                 {"plane_distance_m", g.plane_distance_m},
                                 {"min_height_m", g.min_height_m},
                                 {"max_height_m", g.max_height_m},
                                 {"cluster_tolerance_m", g.cluster_tolerance_m},
                                 {"cluster_point_gap", g.cluster_point_gap},
                                 {"min_cluster_points", integer(g.min_cluster_points)},
                                 {"person_min_head_height_m", g.person.min_head_height_m},
                                 {"person_radius_m", g.person.radius_m},
                                 {"k", integer(n->learning().k)},
                                 {"max_distance", n->learning().max_distance}};
               },
               // Files, and the label matching of learn_to: the node's own.
               {"model", "classify", "learn_to", "match_m"}});
  c.push_back({"learner.multimodal",
               [] {
                 MultimodalLearner* n;
                 auto inst = bound_with_defaults(n);
                 const learning::MultimodalOptions o = n->options();
                 // One band for the clustering and both models.
                 EXPECT_EQ(o.gmr.dtw_band, o.modes.dtw_band);
                 EXPECT_EQ(o.promp.dtw_band, o.modes.dtw_band);
                 return RunsWith{{"model", std::string(o.model == learning::ModeModel::dtw_mean ? "dtw_mean"
                                                       : o.model == learning::ModeModel::promp  ? "promp"
                                                                                                : "gmr")},
                                 {"min_silhouette", o.modes.min_silhouette},
                                 {"max_modes", integer(o.modes.max_modes)},
                                 {"start_sigma", o.start_sigma},
                                 {"shift_to_start", o.shift_to_start},
                                 {"components", integer(o.gmr.gmm.components)},
                                 {"basis", integer(o.promp.basis)},
                                 {"dtw_band", o.modes.dtw_band}};
               },
               {}});
  c.push_back({"demos.csv",
               [] {
                 CsvDemoSource* n;
                 auto inst = bound_with_defaults(n);
                 const learning::CsvDemoOptions& o = n->options();
                 return RunsWith{{"time_column", o.time_column},
                                 {"columns", o.columns},
                                 {"scale", o.scale},
                                 {"rate_hz", o.rate_hz}};
               },
               // The selection of the demonstration source: the node's own.
               {"demonstrations"}});
  c.push_back({"sink.trajectory",
               [] {
                 sinks::TrajectorySink* n;
                 auto inst = bound_with_defaults(n);
                 const sinks::TrajectoryPlotOptions o = n->options();
                 return RunsWith{{"plot_mode", o.mode},
                                 {"unit", o.unit},
                                 {"width", integer(o.width)},
                                 {"height", integer(o.height)}};
               },
               // What is written where, and the plot's title and columns (settled by the trajectory at the end).
               {"path", "name", "format", "plot", "write_demonstrations", "title", "x_column", "y_column"}});
  c.push_back({"sink.images",
               [] {
                 sinks::ImagesSink* n;
                 auto inst = bound_with_defaults(n);
                 const sinks::DrawingOptions& o = n->options();
                 return RunsWith{{"gaze_length_m", o.gaze_length_m},
                                 {"head_radius_m", o.head_radius_m},
                                 {"depth_range_m", list(o.depth_range_m)},
                                 {"topdown_extent_m", list(o.topdown_extent_m)},
                                 {"topdown_size_px", integer(o.topdown_size_px)},
                                 {"min_width_px", integer(o.min_width_px)},
                                 {"cloud_points_max", integer(o.cloud_points_max)}};
               },
               // Where the pictures go and which are written: the sink's own.
               {"path", "write"}});
  c.push_back({"sink.foxglove",
               [] {
                 sinks::FoxgloveSink* n;
                 auto inst = bound_with_defaults(n);
                 const sinks::FoxgloveServer::Options o = n->options();
                 return RunsWith{{"port", integer(o.port)},
                                 {"address", o.address},
                                 {"queue", integer(int(o.queue_limit))}};
               },
               // The port file and the wait for subscribers: the sink's own.
               {"port_file", "wait_for", "wait_timeout_s"}});
  c.push_back({"head_pose.smooth",
               [] {
                 head_pose::SmoothNode* n;
                 auto inst = bound_with_defaults(n);
                 const head_pose::SmootherParams& o = n->options();
                 return RunsWith{{"fps", o.fps},
                                 {"position_noise_m", o.position_noise_m},
                                 {"angle_noise_deg", o.angle_noise_deg},
                                 {"acceleration_m_s2", o.acceleration_m_s2},
                                 {"angular_acceleration_deg_s2", o.angular_acceleration_deg_s2},
                                 {"initial_speed_m_s", o.initial_speed_m_s},
                                 {"initial_rate_deg_s", o.initial_rate_deg_s},
                                 {"gate_m", o.gate_m},
                                 {"max_missed", integer(o.max_missed)}};
               },
               {}});
  c.push_back({"perspective.mental_rotation",
               [] {
                 perspective::MentalRotationNode* n;
                 auto inst = bound_with_defaults(n);
                 const perspective::ViewOptions o = n->options();
                 return RunsWith{{"width", integer(o.width)},
                                 {"height", integer(o.height)},
                                 {"horizontal_fov_deg", o.horizontal_fov_deg},
                                 {"min_depth_m", o.min_depth_m},
                                 {"max_depth_m", o.max_depth_m},
                                 {"point_spacing_m", o.point_spacing_m},
                                 {"max_splat_px", integer(o.max_splat_px)},
                                 {"fill_holes", o.fill_holes},
                                 {"background", list({double(o.background[0]), double(o.background[1]),
                                                      double(o.background[2])})}};
               },
               // Which person's cloud is emitted, and whether views are rendered: the node's own.
               {"person_id", "render"}});
  c.push_back({"calibration.floor_extrinsics",
               [] {
                 calibration::FloorExtrinsicsNode* n;
                 auto inst = bound_with_defaults(n);
                 const calibration::FloorFitOptions& o = n->options();
                 return RunsWith{{"root_height_m", o.root_height_m},
                                 {"distance_m", o.distance_m},
                                 {"max_angle_deg", o.max_angle_deg},
                                 {"band_m", o.band_m},
                                 {"iterations", integer(o.iterations)},
                                 {"min_inliers", integer(o.min_inliers)}};
               },
               // The rough mounting the fit starts from, and when it runs: the node's own.
               {"initial", "tilt_deg", "height_m", "forward_m", "yaw_deg", "mode"}});
  c.push_back({"eval.perception",
               [] {
                 eval::PerceptionEvaluator* n;
                 auto inst = bound_with_defaults(n);
                 const eval::PerceptionMatching& o = n->options();
                 return RunsWith{{"head_radius_m", o.head_radius_m},
                                 {"object_radius_m", o.object_radius_m},
                                 {"person_radius_m", o.person_radius_m}};
               },
               {}});
  c.push_back({"sensor.synthetic_demo",
               [] {
                 sensors::SyntheticDemoSource* n;
                 auto inst = bound_with_defaults(n);
                 const sensors::DemoWorldOptions& o = n->options();
                 return RunsWith{{"clutter_objects", integer(o.clutter_objects)},
                                 {"noise", o.noise},
                                 {"supersample", integer(o.supersample)}};
               },
               // The demonstrations (how many, which, how varied) and the simulated selection: the source's
               // own; cloud_stride: the sensor role's (SensorDriver).
               {"cloud_stride", "demonstrations", "first_demonstration", "selection_margin", "spatial_variation",
                "click_jitter_px"}});
  c.push_back({"sensor.biwi",
               [] {
                 sensors::BiwiPlayer* n;
                 auto inst = bound_with_defaults(n);
                 const sensors::BiwiPlayerOptions& o = n->options();
                 const Eigen::Vector3d& v = o.nose_offset_H;
                 return RunsWith{{"calibration", o.calibration}, {"nose_offset_H_m", list({v.x(), v.y(), v.z()})}};
               },
               // The frames played: the player's own.
               with(kPlayerParams, {"path"})});
  c.push_back({"sensor.pcd_player",
               [] {
                 sensors::PcdPlayer* n;
                 auto inst = bound_with_defaults(n);
                 const sensors::PcdFrameOptions& o = n->options();
                 return RunsWith{{"intrinsics", list(o.intrinsics)},
                                 {"image_size", list(o.image_size)},
                                 {"project_unorganized", o.project_unorganized},
                                 {"max_fit_rms_px", o.max_fit_rms_px}};
               },
               // The files played and DatasetPlayer's parameters (its `intrinsics` is this player's option).
               {"path", "fps", "mount_height_m", "mount_tilt_deg", "mount_forward_m", "first_frame", "max_frames",
                "sequence", "cloud_stride"}});
  c.push_back({"sensor.synthetic_world",
               [] {
                 synthetic::SyntheticWorldNode* n;
                 auto inst = bound_with_defaults(n);
                 const synthetic::WorldStreamOptions& o = n->options();
                 return RunsWith{{"frames", integer(o.frames)}, {"noise", o.noise}};
               },
               // The scene file; cloud_stride: the sensor role's (SensorDriver).
               {"scene", "cloud_stride"}});
  // eval.sides and eval.visibility: the head matching of MatrixEvaluator.
  const auto matching = [](const eval::HeadMatching& o) {
    return RunsWith{{"match", std::string(o.pairing == eval::HeadPairing::position ? "position" : "id")},
                    {"match_radius_m", o.radius_m}};
  };
  c.push_back({"eval.sides",
               [matching] {
                 eval::SidesEvaluator* n;
                 auto inst = bound_with_defaults(n);
                 return matching(n->options());
               },
               {}});
  c.push_back({"eval.visibility",
               [matching] {
                 eval::VisibilityEvaluator* n;
                 auto inst = bound_with_defaults(n);
                 return matching(n->options());
               },
               {}});
#ifdef PERSPECTA_TEST_OPENCV_TRACKER
  c.push_back({"tracker.opencv",
               [] {
                 tracking::OpenCvTrackerNode* n;
                 auto inst = bound_with_defaults(n);
                 const tracking::KcfSettings& k = n->options().kcf;
                 const tracking::CsrtSettings& c = n->options().csrt;
                 return RunsWith{
                                 {"algorithm",
                                  std::string(n->algorithm() == tracking::OpenCvTrackerKind::kcf ? "kcf" : "csrt")},
                                 {"kcf_detect_thresh", k.detect_thresh},
                                 {"kcf_sigma", k.sigma},
                                 {"kcf_lambda", k.lambda},
                                 {"kcf_interp_factor", k.interp_factor},
                                 {"kcf_output_sigma_factor", k.output_sigma_factor},
                                 {"kcf_pca_learning_rate", k.pca_learning_rate},
                                 {"kcf_resize", k.resize},
                                 {"kcf_max_patch_size", integer(k.max_patch_size)},
                                 {"kcf_split_coeff", k.split_coeff},
                                 {"kcf_wrap_kernel", k.wrap_kernel},
                                 {"kcf_compress_feature", k.compress_feature},
                                 {"kcf_compressed_size", integer(k.compressed_size)},
                                 {"kcf_features", k.features},
                                 {"kcf_compressed_features", k.compressed_features},
                                 {"csrt_use_hog", c.use_hog},
                                 {"csrt_use_color_names", c.use_color_names},
                                 {"csrt_use_gray", c.use_gray},
                                 {"csrt_use_rgb", c.use_rgb},
                                 {"csrt_use_channel_weights", c.use_channel_weights},
                                 {"csrt_use_segmentation", c.use_segmentation},
                                 {"csrt_window_function", c.window_function},
                                 {"csrt_kaiser_alpha", c.kaiser_alpha},
                                 {"csrt_cheb_attenuation", c.cheb_attenuation},
                                 {"csrt_padding", c.padding},
                                 {"csrt_template_size", c.template_size},
                                 {"csrt_gsl_sigma", c.gsl_sigma},
                                 {"csrt_filter_lr", c.filter_lr},
                                 {"csrt_weights_lr", c.weights_lr},
                                 {"csrt_admm_iterations", integer(c.admm_iterations)},
                                 {"csrt_histogram_bins", integer(c.histogram_bins)},
                                 {"csrt_histogram_lr", c.histogram_lr},
                                 {"csrt_background_ratio", integer(c.background_ratio)},
                                 {"csrt_number_of_scales", integer(c.number_of_scales)},
                                 {"csrt_scale_step", c.scale_step},
                                 {"csrt_scale_lr", c.scale_lr},
                                 {"csrt_scale_sigma_factor", c.scale_sigma_factor},
                                 {"csrt_psr_threshold", c.psr_threshold}};
               },
               {"init_rect", "init_point"}});
#endif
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

// Kinds with parameters that have no case above, each with the reason. Excluded: the kinds whose
// parameters are not an algorithm's options (what they configure is a connection, not a
// computation). Own parameters only: kinds with no algorithm options struct, every parameter a
// member of the node handed to the algorithm as it is, its one default the declaration (the
// member has none): nothing can disagree, and test_defaults.cpp checks each binds as described.
// Not converted: kinds still without an options() accessor (or still copying members into
// options); issue 14's "defaults declared once" would hold for them only through test_defaults.cpp
// (the bound value is the described default), not by behaviour. None are left: a kind added here
// needs its reason.
const std::map<std::string, std::string> kExcluded = {
    {"dds.publish", "a DDS participant's QoS, domain and topic (transport/dds); no algorithm options"},
    {"dds.subscribe", "a DDS participant's QoS, domain and topic (transport/dds); no algorithm options"},
};
const std::map<std::string, std::string> kOwnParametersOnly = {
    {"demos.lasa", "file, selection and scale go to read_lasa as they are"},
    {"eval.head_pose", "radius_m and per_head are the evaluator's matching and reporting"},
    {"eval.tracking", "lost_px goes to the tracking figures as it is"},
    {"eval.trajectory", "columns, pairing and dtw_band go to the comparison as they are"},
    {"learner.dtw_mean", "dtw_band goes to dtw_mean_trajectory as it is"},
    {"perspective.matrix", "print and json_file: what the node writes"},
    {"sink.json", "path, layout, ports: what the sink writes"},
    {"sink.mcap", "the file, encodings, compression and writer thread of the recording"},
    {"sink.pcd", "path, coordinates, compressed: what the sink writes"},
    {"spatial.left_right", "theta_deg goes to side_from_azimuth (in radians) as it is"},
    {"truth.heads", "the noise added to the true heads"},
    {"truth.objects", "the noise added to the true objects, and their labels"},
};
const std::map<std::string, std::string> kNotConverted = {
};

// The cases above and the three lists are every kind of the build that has parameters, each in
// one of them: a new kind (or a new parameter of a kind without any) fails
// here until it has a case or a reason.
TEST(DefaultsByBehaviour, EveryKindWithParametersIsCoveredOrListedWithAReason) {
  core::PluginRegistry registry;
  for (const auto& p : core::PluginRegistry::default_search_path()) registry.add_path(p);
  std::set<std::string> covered;
  for (const auto& c : cases()) EXPECT_TRUE(covered.insert(c.kind).second) << c.kind << ": two cases";
  std::set<std::string> with_parameters;
  for (const auto& kind : registry.kinds())
    if (!registry.create(kind, kind)->spec().params().empty()) with_parameters.insert(kind);
  ASSERT_GE(with_parameters.size(), 20u) << "the build's plugins were not found";
  for (const auto& kind : with_parameters) {
    const int in = int(covered.count(kind)) + int(kExcluded.count(kind)) + int(kOwnParametersOnly.count(kind)) +
                   int(kNotConverted.count(kind));
    EXPECT_EQ(in, 1) << kind
                     << (in == 0 ? ": has parameters but neither a case nor a reason it has none"
                                 : ": in more than one of the cases, kExcluded, kOwnParametersOnly and kNotConverted");
  }
  for (const auto* listed : {&kExcluded, &kOwnParametersOnly, &kNotConverted})
    for (const auto& [kind, why] : *listed)
      EXPECT_TRUE(with_parameters.count(kind) || !registry.has(kind))
          << kind << " is listed (" << why << ") but has no parameters";
  for (const auto& kind : covered) EXPECT_TRUE(with_parameters.count(kind)) << kind << ": a case without parameters";
  std::cout << "[ coverage ] " << covered.size() << " kinds by behaviour, " << kExcluded.size() << " excluded, "
            << kOwnParametersOnly.size() << " with their own parameters only, " << kNotConverted.size()
            << " not converted, of " << with_parameters.size() << " with parameters\n";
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
