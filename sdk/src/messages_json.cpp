// JSON forms and content hashes of the SDK messages.
#include <cmath>

#include <nlohmann/json.hpp>

#include "perspecta/messages.hpp"

namespace perspecta {
namespace {

using nlohmann::json;

// Rounds to 9 significant digits so that JSON output is stable and readable.
double tidy(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  const double scale = std::pow(10.0, 8 - std::floor(std::log10(std::fabs(v))));
  return std::round(v * scale) / scale;
}
json num(double v) { return std::isfinite(v) ? json(tidy(v)) : json(nullptr); }

template <class Derived>
json vec(const Eigen::MatrixBase<Derived>& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(num(double(v(i))));
  return a;
}
json pose(const Eigen::Isometry3d& T) {
  const Eigen::Vector3d ypr = ypr_from_rotation(T.linear());
  return json{{"t", vec(Eigen::Vector3d(T.translation()))},
              {"ypr_deg", vec(Eigen::Vector3d(rad2deg(ypr[0]), rad2deg(ypr[1]), rad2deg(ypr[2])))}};
}

template <class Derived>
void hash_mat(Hasher& h, const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) h.add_value(double(m(i)));
}
void hash_pose(Hasher& h, const Eigen::Isometry3d& T) { hash_mat(h, T.matrix()); }
template <class Img>
void hash_image(Hasher& h, const Img& img) {
  h.add_value(img.width);
  h.add_value(img.height);
  h.add(img.data.data(), img.data.size() * sizeof(typename Img::value_type));
}
void hash_strings(Hasher& h, const std::vector<std::string>& v) {
  h.add_value(v.size());
  for (const auto& s : v) h.add_string(s);
}
template <class T>
void hash_pod_vector(Hasher& h, const std::vector<T>& v) {
  h.add_value(v.size());
  if (!v.empty()) h.add(v.data(), v.size() * sizeof(T));
}

json matrix_header(std::int64_t index, int heads, int objects, const std::vector<int>& head_ids,
                   const std::vector<int>& object_ids, const std::vector<std::string>& labels) {
  return json{{"index", index}, {"heads", heads},         {"objects", objects},
              {"head_ids", head_ids}, {"object_ids", object_ids}, {"object_labels", labels}};
}

}  // namespace

std::string_view to_string(Side s) {
  switch (s) {
    case Side::left: return "left";
    case Side::central: return "central";
    case Side::right: return "right";
  }
  return "?";
}

void RgbdFrame::to_json(json& out) const {
  out = json{{"index", index},
             {"stamp", num(stamp)},
             {"sequence", sequence},
             {"source", source},
             {"rgb", {{"width", rgb.width}, {"height", rgb.height}}},
             {"depth", {{"width", depth.width}, {"height", depth.height}}},
             {"intrinsics",
              {{"fx", num(intrinsics.fx)}, {"fy", num(intrinsics.fy)}, {"cx", num(intrinsics.cx)},
               {"cy", num(intrinsics.cy)}, {"width", intrinsics.width}, {"height", intrinsics.height}}},
             {"T_R_K", pose(T_R_K)}};
  if (has_world_pose) out["T_W_R"] = pose(T_W_R);
}
void RgbdFrame::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(stamp);
  h.add_value(sequence);
  hash_image(h, rgb);
  hash_image(h, depth);
  h.add_value(intrinsics.fx);
  h.add_value(intrinsics.fy);
  h.add_value(intrinsics.cx);
  h.add_value(intrinsics.cy);
  h.add_value(intrinsics.width);
  h.add_value(intrinsics.height);
  hash_pose(h, T_R_K);
  h.add_value(has_world_pose);
  hash_pose(h, T_W_R);
}

void PointCloud::to_json(json& out) const {
  std::size_t finite = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    if (p.allFinite()) {
      ++finite;
      mean += p.cast<double>();
    }
  if (finite) mean /= double(finite);
  out = json{{"index", index}, {"frame", frame},   {"width", width},           {"height", height},
             {"points", points.size()}, {"finite_points", finite}, {"centroid", vec(mean)},
             {"has_colors", has_colors()}};
}
void PointCloud::hash(Hasher& h) const {
  h.add_value(index);
  h.add_string(frame);
  h.add_value(width);
  h.add_value(height);
  hash_pod_vector(h, points);
  hash_pod_vector(h, colors);
  hash_pose(h, T_R_K);
}

namespace {
json head_json(const HeadPose& hp) {
  const Eigen::Vector3d ypr = hp.ypr_K();
  return json{{"id", hp.id},
              {"centre_K", vec(hp.centre_K)},
              {"nose_K", vec(Eigen::Vector3d(hp.nose_K()))},
              {"ypr_deg_K", vec(Eigen::Vector3d(rad2deg(ypr[0]), rad2deg(ypr[1]), rad2deg(ypr[2])))},
              {"confidence", num(hp.confidence)}};
}
void hash_head(Hasher& h, const HeadPose& hp) {
  h.add_value(hp.id);
  hash_mat(h, hp.centre_K);
  hash_pose(h, hp.T_K_H);
  h.add_value(hp.confidence);
}
}  // namespace

void HeadPoses::to_json(json& out) const {
  json hs = json::array();
  for (const auto& hp : heads) hs.push_back(head_json(hp));
  out = json{{"index", index}, {"heads", hs}, {"T_R_K", pose(T_R_K)}};
}
void HeadPoses::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(heads.size());
  for (const auto& hp : heads) hash_head(h, hp);
  hash_pose(h, T_R_K);
}

void HeadPositions::to_json(json& out) const {
  json ps = json::array();
  for (const auto& p : positions_K) ps.push_back(vec(p));
  out = json{{"index", index}, {"positions_K", ps}};
}
void HeadPositions::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(positions_K.size());
  for (const auto& p : positions_K) hash_mat(h, p);
  hash_pose(h, T_R_K);
}

void Objects::to_json(json& out) const {
  json os = json::array();
  for (const auto& o : objects)
    os.push_back(json{{"id", o.id},
                      {"label", o.label},
                      {"position_R", vec(o.position_R)},
                      {"radius", num(o.radius)},
                      {"confidence", num(o.confidence)}});
  out = json{{"index", index}, {"objects", os}};
}
void Objects::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(objects.size());
  for (const auto& o : objects) {
    h.add_value(o.id);
    h.add_string(o.label);
    hash_mat(h, o.position_R);
    h.add_value(o.radius);
    h.add_value(o.confidence);
  }
}

void VisibilityMatrix::to_json(json& out) const {
  out = matrix_header(index, heads, objects, head_ids, object_ids, object_labels);
  json rows = json::array();
  for (int j = 0; j < heads; ++j) {
    json row = json::array();
    for (int i = 0; i < objects; ++i) {
      const auto& t = at(j, i);
      json trace{{"visible", t.visible}, {"end_K", vec(t.end_K)}};
      if (t.unknown) trace["unknown"] = true;   // absent when false: earlier output unchanged
      row.push_back(std::move(trace));
    }
    rows.push_back(row);
  }
  out["traces"] = rows;
}
void VisibilityMatrix::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(heads);
  h.add_value(objects);
  for (const auto& t : traces) {
    h.add_value(t.visible);
    hash_mat(h, t.from_K);
    hash_mat(h, t.to_K);
    hash_mat(h, t.end_K);
    if (t.unknown) h.add_value(t.unknown);   // only when set: earlier hashes unchanged
  }
}

void SideMatrix::to_json(json& out) const {
  out = matrix_header(index, heads, objects, head_ids, object_ids, object_labels);
  json rows = json::array();
  for (int j = 0; j < heads; ++j) {
    json row = json::array();
    for (int i = 0; i < objects; ++i) {
      const std::size_t k = std::size_t(j) * objects + i;
      json e{{"side", std::string(to_string(sides[k]))}};
      if (k < azimuth_rad.size()) e["azimuth_deg"] = num(rad2deg(azimuth_rad[k]));
      row.push_back(e);
    }
    rows.push_back(row);
  }
  out["sides"] = rows;
}
void SideMatrix::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(heads);
  h.add_value(objects);
  hash_pod_vector(h, sides);
  hash_pod_vector(h, azimuth_rad);
}

void PerceptionMatrix::to_json(json& out) const {
  out = matrix_header(index, heads, objects, head_ids, object_ids, object_labels);
  json rows = json::array();
  for (int j = 0; j < heads; ++j) {
    json row = json::array();
    for (int i = 0; i < objects; ++i) {
      const auto& e = at(j, i);
      row.push_back(json{{"o_H", vec(e.o_H)},
                         {"visible", e.visible},
                         {"side", std::string(to_string(e.side))}});
    }
    rows.push_back(row);
  }
  out["P"] = rows;
}
void PerceptionMatrix::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(heads);
  h.add_value(objects);
  for (const auto& e : entries) {
    hash_mat(h, e.o_H);
    h.add_value(e.visible);
    h.add_value(e.side);
  }
}

void ObjectTrack::to_json(json& out) const {
  out = json{{"index", index},
             {"sequence", sequence},
             {"valid", valid},
             {"box", {num(box.x), num(box.y), num(box.width), num(box.height)}},
             {"point", vec(point)},
             {"score", num(score)},
             {"depth_m", num(depth_m)}};
}
void ObjectTrack::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(sequence);
  h.add_value(valid);
  h.add_value(box);
  hash_mat(h, point);
  h.add_value(score);
  h.add_value(depth_m);
}

void ObjectPose::to_json(json& out) const {
  out = json{{"index", index},
             {"sequence", sequence},
             {"stamp", num(stamp)},
             {"valid", valid},
             {"T_K_O", pose(T_K_O)},
             {"rpy_deg", vec(Eigen::Vector3d(rpy * (180.0 / kPi)))}};
}
void ObjectPose::hash(Hasher& h) const {
  h.add_value(index);
  h.add_value(sequence);
  h.add_value(stamp);
  h.add_value(valid);
  hash_pose(h, T_K_O);
  hash_mat(h, rpy);
}

namespace {
json trajectory_json(const Trajectory& t) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < t.samples.rows(); ++r) rows.push_back(vec(Eigen::VectorXd(t.samples.row(r))));
  json ts = json::array();
  for (double v : t.t) ts.push_back(num(v));
  return json{{"name", t.name}, {"dims", t.dims}, {"t", ts}, {"samples", rows}};
}
void hash_trajectory(Hasher& h, const Trajectory& t) {
  h.add_string(t.name);
  hash_strings(h, t.dims);
  hash_pod_vector(h, t.t);
  h.add_value(t.samples.rows());
  h.add_value(t.samples.cols());
  hash_mat(h, t.samples);
}
}  // namespace

void Trajectory::to_json(json& out) const { out = trajectory_json(*this); }
void Trajectory::hash(Hasher& h) const { hash_trajectory(h, *this); }

void TrajectorySet::to_json(json& out) const {
  json ts = json::array();
  for (const auto& t : trajectories) ts.push_back(trajectory_json(t));
  out = json{{"name", name}, {"trajectories", ts}};
}
void TrajectorySet::hash(Hasher& h) const {
  h.add_string(name);
  h.add_value(trajectories.size());
  for (const auto& t : trajectories) hash_trajectory(h, t);
}

void Metrics::to_json(json& out) const {
  json vs = json::object();
  for (const auto& [k, v] : values) vs[k] = num(v);
  out = json{{"index", index}, {"values", vs}};
}
void Metrics::hash(Hasher& h) const {
  h.add_value(index);
  for (const auto& [k, v] : values) {
    h.add_string(k);
    h.add_value(v);
  }
}

void ImageMessage::to_json(json& out) const {
  out = json{{"index", index}, {"name", name}, {"width", image.width}, {"height", image.height}};
}
void ImageMessage::hash(Hasher& h) const {
  h.add_value(index);
  h.add_string(name);
  hash_image(h, image);
}

void ImageSet::to_json(json& out) const {
  json is = json::array();
  for (std::size_t k = 0; k < images.size(); ++k)
    is.push_back(json{{"name", k < names.size() ? names[k] : std::string()},
                      {"width", images[k].width},
                      {"height", images[k].height}});
  out = json{{"index", index}, {"images", is}};
}
void ImageSet::hash(Hasher& h) const {
  h.add_value(index);
  hash_strings(h, names);
  for (const auto& im : images) hash_image(h, im);
}

void SceneTruth::to_json(json& out) const {
  json hj, sj, oj, vj, sdj;
  heads.to_json(hj);
  skeleton.to_json(sj);
  objects.to_json(oj);
  visibility.to_json(vj);
  sides.to_json(sdj);
  json poses = json::array();
  for (const auto& T : object_poses_K) poses.push_back(pose(T));
  out = json{{"index", index}, {"heads", hj},     {"skeleton", sj},       {"objects", oj},
             {"visibility", vj}, {"sides", sdj}, {"object_poses_K", poses}, {"T_R_K", pose(T_R_K)},
             {"T_W_R", pose(T_W_R)}};
}
void SceneTruth::hash(Hasher& h) const {
  h.add_value(index);
  heads.hash(h);
  skeleton.hash(h);
  objects.hash(h);
  visibility.hash(h);
  sides.hash(h);
  for (const auto& T : object_poses_K) hash_pose(h, T);
  hash_pose(h, T_R_K);
  hash_pose(h, T_W_R);
}

}  // namespace perspecta
