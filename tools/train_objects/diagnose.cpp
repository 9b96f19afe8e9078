#include "diagnose.hpp"

#include <algorithm>
#include <set>
#include <vector>

#include "perspecta/eval/matching.hpp"   // nearest_pairs: eval.perception's greedy matching
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/truth_message.hpp"
#include "perspecta/synthetic/world.hpp"

namespace perspecta::objects {

namespace {

using synthetic::kLabelBarrier;
using synthetic::kLabelObject;
using synthetic::kLabelPerson;

// What the line from the camera to the object's centre meets first, as a reason.
std::string hidden_reason(const std::string& blocker) {
  if (blocker.rfind("barrier", 0) == 0) return "hidden from the camera: behind an occluder";
  if (blocker.rfind("object", 0) == 0) return "hidden from the camera: behind another object";
  if (blocker.rfind("person", 0) == 0) return "hidden from the camera: behind a person";
  if (blocker.empty()) return "hidden from the camera: out of the image";
  return "hidden from the camera: behind the " + blocker;
}

const char* fate_reason(PointFate f) {
  switch (f) {
    case PointFate::invalid: return "no valid depth";
    case PointFate::out_of_range: return "beyond max_range_m";
    case PointFate::no_table: return "no table found";
    case PointFate::off_table_height: return "below the height threshold (min_height_m)";
    case PointFate::outside_outline: return "off the table outline estimate";
    case PointFate::small_cluster: return "too few points (cluster below min_cluster_points)";
    case PointFate::large_cluster: return "in a cluster above max_cluster_points";
    case PointFate::person_part: return "dropped with a person part (person filter)";
    case PointFate::cluster: return "in a cluster";
  }
  return "?";
}

}  // namespace

MissDiagnosis diagnose_misses(const std::shared_ptr<const ObjectClassifier>& model, const DetectorOptions& options,
                             const DiagnoseOptions& d) {
  MissDiagnosis out;
  for (int s = 0; s < d.scenes; ++s) {
    const std::uint64_t seed = d.first_seed + std::uint64_t(s);
    synthetic::SceneGeneratorOptions g;
    g.frames = d.frames;
    synthetic::World world(synthetic::parse_scene(synthetic::generate_table_scene(seed, g), "diagnose"));
    TabletopDetector detector(options, model);
    std::set<int> observed;                 // true objects with a pixel in some frame so far
    std::vector<int> previous_id;           // per true object: tracked id of its last match, -1
    for (int k = 0; k < d.frames; ++k) {
      synthetic::RenderedFrame r = world.render(k, true, seed, true);
      RgbdFrame f;
      f.index = k;
      f.rgb = r.buffers.rgb;
      f.depth = r.buffers.depth;
      f.intrinsics = r.intrinsics;
      f.T_R_K = r.T_R_K;
      const PointCloud cloud = cloud_from_frame(f, 1, true);   // organized: point i is pixel i
      const synthetic::FrameTruth ft = world.truth(k, seed);
      const SceneTruth truth = synthetic::to_scene_truth(ft);
      std::vector<Eigen::Vector3d> heads_R;
      for (const auto& h : truth.heads.heads) heads_R.push_back(truth.T_R_K * h.centre_K);
      TabletopTrace trace;
      const DetectedFrame det = detector.detect(cloud, heads_R, &trace);
      const TabletopResult& res = det.result;
      const auto& emitted = det.objects.objects;
      std::vector<Eigen::Vector3d> centres;
      for (const auto& o : emitted) centres.push_back(o.position_R);
      const auto& to = truth.objects.objects;
      std::vector<Eigen::Vector3d> true_centres;
      for (const auto& o : to) true_centres.push_back(o.position_R);
      const std::vector<int> pair = eval::nearest_pairs(centres, true_centres, d.match_m);
      std::vector<int> emitted_of_true(to.size(), -1);
      for (std::size_t e = 0; e < pair.size(); ++e)
        if (pair[e] >= 0) emitted_of_true[std::size_t(pair[e])] = int(e);
      if (previous_id.empty()) previous_id.assign(to.size(), -1);
      out.remembered += int(det.remembered);

      // Per cluster: points of each source label (object / barrier / person / other).
      const auto& lab = r.buffers.label.data;
      std::vector<std::map<int, int>> composition(res.clusters.size());
      std::vector<int> pixels(to.size(), 0);
      for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        if (!cloud.points[i].allFinite()) continue;
        const int l = lab[i];
        if (l >= kLabelObject && l < kLabelPerson && std::size_t(l - kLabelObject) < to.size())
          ++pixels[std::size_t(l - kLabelObject)];
        if (trace.cluster[i] >= 0) ++composition[std::size_t(trace.cluster[i])][l];
      }

      ++out.frames;
      for (std::size_t t = 0; t < to.size(); ++t) {
        ++out.true_objects;
        if (pixels[t] > 0) observed.insert(int(t));
        if (!observed.count(int(t))) ++out.never_observed;
        if (const int e = emitted_of_true[t]; e >= 0) {
          ++out.found;
          out.right_labels += emitted[std::size_t(e)].label == to[t].label;
          out.found_remembered += det.cluster[std::size_t(e)] < 0;
          if (previous_id[t] >= 0 && previous_id[t] != emitted[std::size_t(e)].id) ++out.id_changes;
          previous_id[t] = emitted[std::size_t(e)].id;
          continue;
        }
        std::string reason;
        const int own = kLabelObject + int(t);
        if (pixels[t] == 0) {
          const Eigen::Isometry3d T_W_K = ft.T_W_R * ft.T_R_K;
          const Eigen::Vector3d cam_W = T_W_K.translation(), c_W = ft.objects[t].centre_W;
          const Eigen::Vector3d p_K = T_W_K.inverse() * c_W;
          const Eigen::Vector3d p_opt(-p_K.y(), -p_K.z(), p_K.x());
          bool in_image = p_opt.z() > 0;
          if (in_image) {
            const Eigen::Vector2d uv = r.intrinsics.project_optical(p_opt);
            in_image = uv.x() >= 0 && uv.y() >= 0 && uv.x() < r.intrinsics.width && uv.y() < r.intrinsics.height;
          }
          reason = in_image ? hidden_reason(world.line_of_sight(k, cam_W, c_W, int(t), -1).blocker)
                            : hidden_reason("");
        } else {
          // The fate of most of its points; the cluster holding most of them.
          std::map<PointFate, int> fates;
          std::map<int, int> in_cluster;
          for (std::size_t i = 0; i < cloud.points.size(); ++i) {
            if (lab[i] != own || !cloud.points[i].allFinite()) continue;
            ++fates[trace.fate[i]];
            if (trace.cluster[i] >= 0) ++in_cluster[trace.cluster[i]];
          }
          if (in_cluster.empty()) {
            PointFate f = PointFate::invalid;
            int n = -1;
            for (const auto& [fate, count] : fates)
              if (count > n) n = count, f = fate;
            reason = fate_reason(f);
          } else {
            int c = -1, n = -1;
            for (const auto& [cl, count] : in_cluster)
              if (count > n) n = count, c = cl;
            int other_object = 0, barrier = 0, person = 0;
            for (const auto& [l, count] : composition[std::size_t(c)]) {
              if (l == own) continue;
              if (l >= kLabelPerson) person += count;
              else if (l >= kLabelObject) other_object += count;
              else if (l >= kLabelBarrier) barrier += count;
            }
            const double dist = (res.clusters[std::size_t(c)].centre_R - to[t].position_R).norm();
            const bool kept = std::find(det.cluster.begin(), det.cluster.end(), c) != det.cluster.end();
            if (person >= d.merged_min_points) reason = "merged with a person";
            else if (barrier >= d.merged_min_points) reason = "merged with an occluder";
            else if (other_object >= d.merged_min_points) reason = "merged with another object";
            else if (!kept) reason = "dropped by the classifier as '" + det.cluster_label[std::size_t(c)] + "'";
            else if (dist > d.match_m) reason = "centre estimate off by more than match_m (partly seen)";
            else reason = "its cluster was paired with another true object";
          }
        }
        ++out.misses[reason];
      }
      // Spurious: emitted objects paired with no true object, by what their points are.
      for (std::size_t e = 0; e < pair.size(); ++e) {
        if (pair[e] >= 0) continue;
        const int c = det.cluster[e];
        std::string what;
        if (c < 0) {
          what = "remembered (not observed in this frame)";
        } else {
          int best_label = -1, n = -1;
          for (const auto& [l, count] : composition[std::size_t(c)])
            if (count > n) n = count, best_label = l;
          if (best_label >= kLabelPerson) what = "part of a person";
          else if (best_label >= kLabelObject)
            what = "part of a true object, centre more than match_m off (split or partly seen)";
          else if (best_label >= kLabelBarrier) what = "part of an occluder, labelled '" + emitted[e].label + "'";
          else if (best_label == synthetic::kLabelTable) what = "the table (edge or noise)";
          else what = "the room";
        }
        ++out.spurious[what];
      }
    }
  }
  return out;
}

}  // namespace perspecta::objects
