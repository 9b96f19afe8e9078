#include "perspecta/objects/tabletop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "perspecta/objects/table_plane.hpp"
#include "perspecta/objects/voxel_clusters.hpp"

namespace perspecta::objects {

std::filesystem::path default_objects_model() {
  if (const char* env = std::getenv("PERSPECTA_MODELS"); env && *env) return std::filesystem::path(env) / "objects.json";
  return std::filesystem::path(PERSPECTA_MODELS_DIR) / "objects.json";
}

TabletopResult segment_tabletop(const std::vector<Eigen::Vector3f>& points_K,
                                const std::vector<std::array<std::uint8_t, 3>>& colors, const Eigen::Isometry3d& T_R_K,
                                const TabletopOptions& o, const std::vector<Eigen::Vector3d>& heads_R,
                                TabletopTrace* trace) {
  TabletopResult res;
  if (trace) {
    trace->fate.assign(points_K.size(), PointFate::invalid);
    trace->cluster.assign(points_K.size(), -1);
  }
  // Marks the points of `all` (indices) with a fate.
  std::vector<std::size_t> source;
  auto mark = [&](std::size_t i_all, PointFate f) {
    if (trace) trace->fate[source[i_all]] = f;
  };
  const bool coloured = colors.size() == points_K.size();
  // Points in R in front of the robot; `source` maps them back to points_K (colours).
  std::vector<Eigen::Vector3f> all;
  all.reserve(points_K.size());
  source.reserve(points_K.size());
  const Eigen::Isometry3f T = T_R_K.cast<float>();
  const float r2 = float(o.max_range_m * o.max_range_m);
  for (std::size_t i = 0; i < points_K.size(); ++i) {
    if (!points_K[i].allFinite()) continue;
    const Eigen::Vector3f p = T * points_K[i];
    if (p.x() <= 0 || p.x() * p.x() + p.y() * p.y() > r2) {
      if (trace) trace->fate[i] = PointFate::out_of_range;
      continue;
    }
    if (trace) trace->fate[i] = PointFate::no_table;
    all.push_back(p);
    source.push_back(i);
    res.band_points += p.z() >= o.table_z_min_m && p.z() <= o.table_z_max_m;
  }
  if (int(res.band_points) < o.min_table_points) return res;

  // The table: the densest horizontal plane of the band and its outline.
  TablePlaneOptions tp;
  tp.z_min_m = o.table_z_min_m, tp.z_max_m = o.table_z_max_m;
  tp.plane_distance_m = o.plane_distance_m;
  tp.max_tilt_deg = o.max_tilt_deg;
  tp.min_points = o.min_table_points;
  tp.min_width_m = o.min_table_width_m;
  const TablePlane table = find_table_plane(all, tp);
  if (!table.found) return res;
  res.table_found = true;
  res.table_points = table.points;
  res.table_z_R = table.table_z();

  // What stands on it: points min..max height above the plane inside the outline (a prism).
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& q : table.hull) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  lo.array() -= o.outline_margin_m, hi.array() += o.outline_margin_m;
  std::vector<Eigen::Vector3f> on_table;
  std::vector<int> on_index;   // into `all`
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Eigen::Vector2d xy = all[i].head<2>().cast<double>();
    if (xy.x() < lo.x() || xy.y() < lo.y() || xy.x() > hi.x() || xy.y() > hi.y()) {
      if (trace) {
        const double h = all[i].z() - table.height_at(xy);
        mark(i, h < o.min_height_m || h > o.max_height_m ? PointFate::off_table_height : PointFate::outside_outline);
      }
      continue;
    }
    const double h = all[i].z() - table.height_at(xy);
    if (h < o.min_height_m || h > o.max_height_m) {
      mark(i, PointFate::off_table_height);
      continue;
    }
    if (!table.inside(xy, o.outline_margin_m)) {
      mark(i, PointFate::outside_outline);
      continue;
    }
    on_table.push_back(all[i]);
    on_index.push_back(int(i));
  }
  if (on_table.empty()) return res;

  // The people: heads low over the table are objects taken for heads (PersonFilterOptions).
  std::vector<Eigen::Vector3d> people;
  for (const Eigen::Vector3d& h : heads_R) {
    const bool on_table =
        table.inside(h.head<2>()) && h.z() - table.height_at(h.head<2>()) < o.person.min_head_height_m;
    if (on_table) ++res.heads_on_table;
    else people.push_back(h);
  }

  // Objects: connected clusters of those points (indices below are into `all`).
  if (trace)
    for (int i : on_index) mark(std::size_t(i), PointFate::small_cluster);   // until a cluster takes it
  std::vector<std::vector<int>> clusters =
      voxel_clusters(on_table, o.cluster_tolerance_m / 2, o.min_cluster_points, o.cluster_point_gap);
  const double top_z = res.table_z_R + o.max_height_m;
  std::vector<Eigen::Vector3f> pts;
  std::vector<std::vector<int>> kept;
  for (auto& cl : clusters) {
    if (int(cl.size()) > o.max_cluster_points) {
      for (int i : cl) mark(std::size_t(on_index[std::size_t(i)]), PointFate::large_cluster);
      continue;
    }
    pts.clear();
    for (int i : cl) pts.push_back(on_table[std::size_t(i)]);
    if (is_person_part(pts, people, top_z, o.person)) {
      ++res.person_parts;
      for (int i : cl) mark(std::size_t(on_index[std::size_t(i)]), PointFate::person_part);
      continue;
    }
    for (int& i : cl) i = on_index[std::size_t(i)];
    kept.push_back(std::move(cl));
  }
  clusters = std::move(kept);

  const Eigen::Vector3d cam = T_R_K.translation();
  for (const auto& cl : clusters) {
    TabletopCluster c;
    c.points = cl.size();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    double top = -1e9;
    Eigen::Vector3d bgr = Eigen::Vector3d::Zero();
    double value = 0, value2 = 0;   // brightness max(b, g, r) / 255: sum and sum of squares
    for (int i : cl) {
      const Eigen::Vector3d p = all[std::size_t(i)].cast<double>();
      mean += p;
      top = std::max(top, p.z());
      if (coloured) {
        const auto& col = colors[source[std::size_t(i)]];
        bgr += Eigen::Vector3d(col[0], col[1], col[2]);
        const double v = std::max({col[0], col[1], col[2]}) / 255.0;
        value += v, value2 += v * v;
      }
    }
    mean /= double(c.points);
    bgr /= double(c.points);
    value /= double(c.points), value2 /= double(c.points);
    c.features.value_spread = std::sqrt(std::max(0.0, value2 - value * value));
    // A box in the horizontal frame of the line of sight: u from the camera to the
    // cluster, v across it. The camera looks down, so tops and fronts are seen: the box
    // centre of the seen points estimates the object's centre.
    Eigen::Vector2d u = (mean - cam).head<2>();
    u = u.norm() > 1e-9 ? Eigen::Vector2d(u.normalized()) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d v(-u.y(), u.x());
    double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
    for (int i : cl) {
      const Eigen::Vector2d q = all[std::size_t(i)].head<2>().cast<double>();
      u0 = std::min(u0, q.dot(u)), u1 = std::max(u1, q.dot(u));
      v0 = std::min(v0, q.dot(v)), v1 = std::max(v1, q.dot(v));
    }
    const double height = top - res.table_z_R;
    const Eigen::Vector2d xy = 0.5 * (u0 + u1) * u + 0.5 * (v0 + v1) * v;
    c.centre_R = Eigen::Vector3d(xy.x(), xy.y(), res.table_z_R + height / 2);
    c.features.height_m = height;
    c.features.width_m = v1 - v0;
    c.features.depth_m = u1 - u0;
    c.features.mean_bgr = {bgr.x(), bgr.y(), bgr.z()};
    c.radius = 0.5 * std::sqrt(c.features.width_m * c.features.width_m + c.features.depth_m * c.features.depth_m +
                               height * height);
    res.clusters.push_back(c);
  }
  std::vector<std::size_t> order(res.clusters.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Vector3d &p = res.clusters[a].centre_R, &q = res.clusters[b].centre_R;
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  std::vector<TabletopCluster> sorted;
  sorted.reserve(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted.push_back(res.clusters[order[k]]);
    if (trace)
      for (int i : clusters[order[k]]) {
        mark(std::size_t(i), PointFate::cluster);
        trace->cluster[source[std::size_t(i)]] = int(k);
      }
  }
  res.clusters = std::move(sorted);
  return res;
}

bool hidden_from_camera(const std::vector<Eigen::Vector3f>& points_K, const Eigen::Vector3d& centre_K, double radius,
                        double corridor_m, int min_points) {
  const double range = centre_K.norm();
  if (range <= 1e-9) return false;
  const Eigen::Vector3f d = (centre_K / range).cast<float>();
  const float far = float(range - radius - corridor_m), near = 0.05f, c2 = float(corridor_m * corridor_m);
  if (far <= near) return false;
  int n = 0;
  for (const auto& p : points_K) {
    const float t = p.dot(d);   // NaN points fail every comparison
    if (!(t > near && t < far)) continue;
    if (p.squaredNorm() - t * t <= c2 && ++n >= min_points) return true;
  }
  return false;
}

void TabletopNode::setup(Spec& s) {
  s.describe(
      "Markerless objects on a table (paper A §III-C): the table plane (densest horizontal plane of a height band, "
      "least squares), the connected clusters above it inside its outline less the parts of people (near a head, or "
      "rising out of the table region), each labelled by a k-nearest-neighbour classifier of shape and colour (the "
      "committed models/objects.json by default; learn_to: learn from a synthetic scene's truth) and tracked so that "
      "objects keep their id; an object seen before and now hidden from the camera is reported at its last place for "
      "remember_frames frames with confidence 0 (object permanence). Metrics: empty_cloud, no_table, band_points, "
      "table_points, table_z_m, clusters, person_parts, heads_on_table, objects, remembered.");
  s.input<PointCloud>("cloud", "the scene (camera body frame K, with T_R_K)");
  s.optional_input<HeadPoses>("heads", "the people's heads: clusters at them are not objects");
  s.optional_input<SceneTruth>("truth", "ground truth to learn labels from (learn_to)");
  s.output<Objects>("objects",
                    "the objects found: centres in R, labels, bounding radii, ids stable across frames; confidence 0: "
                    "not observed in this frame, remembered at its last place");
  s.output<Metrics>("metrics", "per frame: what was found, and why nothing was (no_table: 1)");
  // The detector's parameters are bound into its options (their defaults are DetectorOptions'),
  // the learning classifier's into it (ObjectClassifier's); the rest are the node's own (their
  // defaults are these declarations).
  DetectorOptions& o = opt_;
  const DetectorOptions d;
  const ObjectClassifier dc;
  s.param(model_file_, "model", "classifier model (JSON); empty: the committed models/objects.json", "").input_file();
  s.param(classify_, "classify", "label clusters with the model (false: every cluster is 'object')", true);
  s.param(o.track, "track", "keep object ids across frames (false: ids are the order of the frame's clusters)",
          d.track);
  s.param(o.tracking.gate_m, "track_gate_m", "tracking: largest motion of an object between frames (m)",
          d.tracking.gate_m)
      .range(0.001, 5.0);
  s.param(o.tracking.reentry_m, "track_reentry_m",
          "tracking: a lost object of the same label re-entering within this distance keeps its id (m)",
          d.tracking.reentry_m)
      .range(0.0, 100.0);
  s.param(o.tracking.remember_frames, "remember_frames",
          "tracking: an object seen before and now hidden from the camera stays at its last place this many frames "
          "(0: never)",
          d.tracking.remember_frames)
      .range(0, 100000);
  s.param(learn_to_, "learn_to", "learn a classifier from `truth` and write it here at the end (JSON)", "")
      .output_path();
  s.param(match_m_, "match_m", "learning: a cluster takes the label of the true object within this distance (m)", 0.08)
      .range(0.001, 1.0);
  s.param(learning_.k, "k", "learning: neighbours that vote", dc.k).range(1, 50);
  s.param(learning_.max_distance, "max_distance",
          "learning: farther than this (standardised) from every example: unknown", dc.max_distance)
      .range(0.1, 100.0);
  s.param(o.keep_unknown, "keep_unknown", "emit clusters no class fits, labelled 'unknown'", d.keep_unknown);
  s.param(o.ignore_labels, "ignore_labels",
          "classes that stand on the table but are not objects (the model learns occluders: boards, boxes)",
          d.ignore_labels);
  s.param(o.segment.table_z_min_m, "table_z_min_m", "lowest table height searched, in R (m)", d.segment.table_z_min_m)
      .range(-10, 10);
  s.param(o.segment.table_z_max_m, "table_z_max_m", "highest table height searched, in R (m)", d.segment.table_z_max_m)
      .range(-10, 10);
  s.param(o.segment.max_range_m, "max_range_m", "points farther than this from R (horizontally) are ignored (m)",
          d.segment.max_range_m)
      .range(0.1, 100);
  s.param(o.segment.min_table_width_m, "min_table_width_m",
          "narrowest extent of the table's outline (m): a horizontal slice of a wall is not a table",
          d.segment.min_table_width_m)
      .range(0.0, 100.0);
  s.param(o.segment.outline_margin_m, "outline_margin_m",
          "object points up to this far outside the table's outline count as on it (m): the outline is the seen "
          "table, and objects at its far edge hide the table behind them",
          d.segment.outline_margin_m)
      .range(0.0, 1.0);
  s.param(o.segment.plane_distance_m, "plane_distance_m", "inlier distance of the table plane (m)",
          d.segment.plane_distance_m)
      .range(0.001, 0.5);
  s.param(o.segment.min_height_m, "min_height_m", "object points at least this far above the table (m)",
          d.segment.min_height_m)
      .range(0.0, 1.0);
  s.param(o.segment.max_height_m, "max_height_m", "object points at most this far above the table (m)",
          d.segment.max_height_m)
      .range(0.01, 5.0);
  s.param(o.segment.cluster_tolerance_m, "cluster_tolerance_m",
          "clustering distance (m): voxels of half this size join", d.segment.cluster_tolerance_m)
      .range(0.001, 1.0);
  s.param(o.segment.cluster_point_gap, "cluster_point_gap",
          "clustering: neighbouring voxels join only when two of their points are within the voxel size (half of "
          "cluster_tolerance_m), so objects standing that far apart are not merged",
          d.segment.cluster_point_gap);
  s.param(o.segment.min_cluster_points, "min_cluster_points", "smallest cluster kept", d.segment.min_cluster_points)
      .range(1, 10000000);
  s.param(o.segment.person.min_head_height_m, "person_min_head_height_m",
          "a head whose centre is over the table and less than this above it is an object taken for a head: it "
          "excludes nothing (m)",
          d.segment.person.min_head_height_m)
      .range(0.0, 2.0);
  s.param(o.segment.person.radius_m, "person_radius_m",
          "clusters with a point this close (horizontally) to a head centre are the person (m)",
          d.segment.person.radius_m)
      .range(0.0, 2.0);
}

void TabletopNode::open(Context& c) {
  if (opt_.segment.table_z_max_m <= opt_.segment.table_z_min_m)
    throw InvalidInput(c.node_name() + ": table_z_max_m must be above table_z_min_m");
  std::shared_ptr<const ObjectClassifier> classifier;
  if (classify_ && learn_to_.empty()) {
    const std::filesystem::path model = model_file_.empty() ? default_objects_model() : std::filesystem::path(model_file_);
    if (!std::filesystem::exists(model))
      throw InvalidInput(c.node_name() + ": model: " + model.string() +
                         " does not exist (the committed default is models/objects.json; classify: false labels "
                         "every cluster 'object')");
    classifier = std::make_shared<const ObjectClassifier>(ObjectClassifier::load(model));
  }
  detector_ = std::make_unique<TabletopDetector>(opt_, std::move(classifier));
  ObjectClassifier fresh;   // no examples, the bound k and max_distance
  fresh.k = learning_.k;
  fresh.max_distance = learning_.max_distance;
  learning_ = std::move(fresh);
  last_problem_.clear();
}

TabletopDetector::TabletopDetector(DetectorOptions options, std::shared_ptr<const ObjectClassifier> classifier)
    : o_(std::move(options)), classifier_(std::move(classifier)), tracker_(o_.tracking) {}

DetectedFrame TabletopDetector::detect(const PointCloud& cloud, const std::vector<Eigen::Vector3d>& heads_R,
                                       TabletopTrace* trace) {
  DetectedFrame f;
  f.result = segment_tabletop(cloud.points, cloud.colors, cloud.T_R_K, o_.segment, heads_R, trace);
  f.objects.index = cloud.index;
  std::vector<Detection> det;
  for (std::size_t k = 0; k < f.result.clusters.size(); ++k) {
    const TabletopCluster& cl = f.result.clusters[k];
    Object o;
    o.position_R = cl.centre_R;
    o.radius = cl.radius;
    if (classifier_) {
      const auto res = classifier_->classify(cl.features);
      f.cluster_label.push_back(res.label);
      if (res.label == "unknown" && !o_.keep_unknown) continue;
      if (std::find(o_.ignore_labels.begin(), o_.ignore_labels.end(), res.label) != o_.ignore_labels.end()) continue;
      o.label = res.label;
      o.confidence = res.confidence;
    } else {
      o.label = "object";
      f.cluster_label.push_back(o.label);
    }
    o.id = int(f.objects.objects.size());
    det.push_back({o.position_R, o.label, o.confidence, o.radius});
    f.objects.objects.push_back(std::move(o));
    f.cluster.push_back(int(k));
  }
  if (!o_.track) return f;
  const std::vector<TrackedObject> ids = tracker_.update(det);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    f.objects.objects[k].id = ids[k].id;
    f.objects.objects[k].label = ids[k].label;
  }
  // Object permanence, only on a frame with a table: a frame without one reports nothing.
  if (!f.result.table_found) return f;
  const Eigen::Isometry3d T_K_R = cloud.T_R_K.inverse();
  for (const RememberedObject& m : tracker_.remembered([&](const Eigen::Vector3d& p_R, double radius) {
         return hidden_from_camera(cloud.points, T_K_R * p_R, radius);
       })) {
    Object o;
    o.id = m.id;
    o.label = m.label;
    o.position_R = m.position_R;
    o.radius = m.radius;
    o.confidence = 0;   // not observed in this frame
    f.objects.objects.push_back(std::move(o));
    f.cluster.push_back(-1);
    ++f.remembered;
  }
  return f;
}

void TabletopNode::process(Context& c) {
  auto cloud = c.get<PointCloud>("cloud");
  if (cloud->frame != "K")
    throw InvalidInput(c.node_name() + ": expected a cloud in the camera body frame K, got frame '" + cloud->frame + "'");
  std::vector<Eigen::Vector3d> heads_R;
  if (auto heads = c.get_if<HeadPoses>("heads"))
    for (const HeadPose& h : heads->heads) heads_R.push_back(cloud->T_R_K * h.centre_K);
  DetectedFrame f = detector_->detect(*cloud, heads_R);
  const TabletopResult& r = f.result;
  if (!learn_to_.empty()) {
    auto truth = c.get_if<SceneTruth>("truth");
    if (!truth) throw InvalidInput(c.node_name() + ": learn_to needs the `truth` input connected");
    for (const auto& cl : r.clusters) {
      const Object* best = nullptr;
      double bd = match_m_;
      for (const Object& o : truth->objects.objects) {
        const double d = (o.position_R - cl.centre_R).norm();
        if (d < bd) bd = d, best = &o;
      }
      if (best) learning_.add(best->label, cl.features);
    }
  }
  // Why nothing was found, once per change of reason (the metrics say it every frame).
  std::string problem;
  if (cloud->points.empty()) problem = "the cloud is empty";
  else if (!r.table_found)
    problem = "no table: " + std::to_string(r.band_points) + " points in the height band [" +
              std::to_string(opt_.segment.table_z_min_m) + ", " + std::to_string(opt_.segment.table_z_max_m) +
              "] m of R, no horizontal plane with " + std::to_string(opt_.segment.min_table_points) +
              " of them and an outline at least " + std::to_string(opt_.segment.min_table_width_m) + " m wide";
  if (problem != last_problem_ && !problem.empty())
    c.log("frame " + std::to_string(cloud->index) + ": " + problem + "; no objects");
  last_problem_ = problem;
  Metrics m;
  m.index = cloud->index;
  m.set("empty_cloud", cloud->points.empty() ? 1.0 : 0.0);
  m.set("no_table", r.table_found ? 0.0 : 1.0);
  m.set("band_points", double(r.band_points));
  m.set("table_points", double(r.table_points));
  m.set("table_z_m", r.table_found ? r.table_z_R : std::nan(""));
  m.set("clusters", double(r.clusters.size() + r.person_parts));
  m.set("person_parts", double(r.person_parts));
  m.set("heads_on_table", double(r.heads_on_table));
  m.set("objects", double(f.objects.objects.size()));
  m.set("remembered", double(f.remembered));
  c.emit("metrics", std::move(m));
  c.emit("objects", std::move(f.objects));
}

void TabletopNode::finish(Context& c) {
  if (learn_to_.empty()) return;
  learning_.fit();   // throws when nothing was learnt
  learning_.save(learn_to_);
  c.log("learnt " + std::to_string(learning_.size()) + " labelled clusters of " +
        std::to_string(learning_.classes().size()) + " classes into " + learn_to_);
}

}  // namespace perspecta::objects
