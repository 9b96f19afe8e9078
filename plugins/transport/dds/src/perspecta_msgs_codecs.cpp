// perspecta's result messages <-> perspecta_msgs (one topic each, exact doubles).
#include <cmath>

#include "perspecta/dds/borrow.hpp"
#include "perspecta/dds/codec.hpp"
#include "perspecta/dds/received_text.hpp"
#include "perspecta/dds/ros_time.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/messages/tracking.hpp"
#include "perspecta/messages/trajectory.hpp"
#include "perspecta_msgs.h"

namespace perspecta::dds {

namespace {

void put3(double* out, const Eigen::Vector3d& v) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}
Eigen::Vector3d get3(const double* in) { return {in[0], in[1], in[2]}; }

template <class Seq>
void borrow_labels(Seq& seq, const std::vector<std::string>& labels, Arena& arena) {
  char** p = arena.array<char*>(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) p[i] = borrow(labels[i]);
  borrow(seq, p, labels.size());
}
std::vector<std::string> labels_of(const dds_sequence_string& s) {
  std::vector<std::string> out;
  for (std::uint32_t i = 0; i < s._length; ++i) out.push_back(received_text(s._buffer[i]));
  return out;
}
template <class Seq>
auto vector_of(const Seq& s) {
  return std::vector<std::remove_pointer_t<decltype(s._buffer)>>(s._buffer, s._buffer + s._length);
}

InvalidInput malformed(const std::string& topic, const std::string& type, const std::string& why) {
  return InvalidInput("topic '" + topic + "': malformed " + type + ": " + why);
}

// Matrices (S, L, P) share their shape: heads x objects, with ids and labels.
template <class C, class M>
void fill_shape(C& out, const M& m, Arena& arena) {
  out.index = m.index;
  out.heads = m.heads;
  out.objects = m.objects;
  borrow(out.head_ids, m.head_ids.data(), m.head_ids.size());
  borrow(out.object_ids, m.object_ids.data(), m.object_ids.size());
  borrow_labels(out.object_labels, m.object_labels, arena);
}
template <class C, class M>
void read_shape(const C& in, M& m, std::uint32_t entries, const std::string& topic, const std::string& type) {
  if (in.heads < 0 || in.objects < 0 || std::uint64_t(in.heads) * std::uint64_t(in.objects) != entries)
    throw malformed(topic, type,
                    std::to_string(entries) + " entries for " + std::to_string(in.heads) + " heads x " +
                        std::to_string(in.objects) + " objects");
  // With no entries, N heads x 0 objects passes for any N: bounded, so that no consumer loops
  // over billions of heads (as a Trajectory's rows x 0 columns did, the dds_sample fuzz target).
  constexpr std::int32_t kMaxExtent = 1 << 20;
  if (in.heads > kMaxExtent || in.objects > kMaxExtent)
    throw malformed(topic, type,
                    std::to_string(in.heads) + " heads x " + std::to_string(in.objects) +
                        " objects is implausible (at most " + std::to_string(kMaxExtent) + " each)");
  m.index = in.index;
  m.heads = in.heads;
  m.objects = in.objects;
  m.head_ids = vector_of(in.head_ids);
  m.object_ids = vector_of(in.object_ids);
  m.object_labels = labels_of(in.object_labels);
}

// ---- HeadPoses, HeadPositions, Objects (also parts of SceneTruth) ----

void fill(perspecta_msgs_msg_dds__HeadPoses_& out, const HeadPoses& m, Arena& arena) {
  out.header.frame_id = const_cast<char*>("camera_link");
  out.index = m.index;
  auto* h = arena.array<perspecta_msgs_msg_dds__HeadPose_>(m.heads.size());
  for (std::size_t j = 0; j < m.heads.size(); ++j) {
    h[j].id = m.heads[j].id;
    put3(h[j].centre_k, m.heads[j].centre_K);
    put_pose(h[j].t_k_h, m.heads[j].T_K_H);
    h[j].confidence = m.heads[j].confidence;
  }
  borrow(out.heads, h, m.heads.size());
  put_pose(out.t_r_k, m.T_R_K);
}
HeadPoses read(const perspecta_msgs_msg_dds__HeadPoses_& in) {
  HeadPoses m;
  m.index = in.index;
  for (std::uint32_t j = 0; j < in.heads._length; ++j) {
    const auto& h = in.heads._buffer[j];
    HeadPose p;
    p.id = h.id;
    p.centre_K = get3(h.centre_k);
    p.T_K_H = get_pose(h.t_k_h);
    p.confidence = h.confidence;
    m.heads.push_back(p);
  }
  m.T_R_K = get_pose(in.t_r_k);
  return m;
}

void fill(perspecta_msgs_msg_dds__HeadPositions_& out, const HeadPositions& m, Arena& arena) {
  out.header.frame_id = const_cast<char*>("camera_link");
  out.index = m.index;
  auto* p = arena.array<perspecta_msgs_msg_dds__Point3_>(m.positions_K.size());
  for (std::size_t j = 0; j < m.positions_K.size(); ++j)
    p[j] = {m.positions_K[j].x(), m.positions_K[j].y(), m.positions_K[j].z()};
  borrow(out.positions_k, p, m.positions_K.size());
  put_pose(out.t_r_k, m.T_R_K);
}
HeadPositions read(const perspecta_msgs_msg_dds__HeadPositions_& in) {
  HeadPositions m;
  m.index = in.index;
  for (std::uint32_t j = 0; j < in.positions_k._length; ++j) {
    const auto& p = in.positions_k._buffer[j];
    m.positions_K.emplace_back(p.x, p.y, p.z);
  }
  m.T_R_K = get_pose(in.t_r_k);
  return m;
}

void fill(perspecta_msgs_msg_dds__Objects_& out, const Objects& m, Arena& arena) {
  out.header.frame_id = const_cast<char*>("base_link");
  out.index = m.index;
  auto* o = arena.array<perspecta_msgs_msg_dds__Object_>(m.objects.size());
  for (std::size_t i = 0; i < m.objects.size(); ++i) {
    o[i].id = m.objects[i].id;
    o[i].label = borrow(m.objects[i].label);
    put3(o[i].position_r, m.objects[i].position_R);
    o[i].radius = m.objects[i].radius;
    o[i].confidence = m.objects[i].confidence;
  }
  borrow(out.objects, o, m.objects.size());
}
Objects read(const perspecta_msgs_msg_dds__Objects_& in) {
  Objects m;
  m.index = in.index;
  for (std::uint32_t i = 0; i < in.objects._length; ++i) {
    const auto& o = in.objects._buffer[i];
    Object x;
    x.id = o.id;
    x.label = received_text(o.label);
    x.position_R = get3(o.position_r);
    x.radius = o.radius;
    x.confidence = o.confidence;
    m.objects.push_back(x);
  }
  return m;
}

// ---- S, L, P ----

void fill(perspecta_msgs_msg_dds__VisibilityMatrix_& out, const VisibilityMatrix& m, Arena& arena) {
  out.header.frame_id = const_cast<char*>("camera_link");
  fill_shape(out, m, arena);
  auto* t = arena.array<perspecta_msgs_msg_dds__LineOfSight_>(m.traces.size());
  for (std::size_t k = 0; k < m.traces.size(); ++k) {
    t[k].visible = m.traces[k].visible;
    put3(t[k].from_k, m.traces[k].from_K);
    put3(t[k].to_k, m.traces[k].to_K);
    put3(t[k].end_k, m.traces[k].end_K);
  }
  borrow(out.traces, t, m.traces.size());
}
VisibilityMatrix read(const perspecta_msgs_msg_dds__VisibilityMatrix_& in, const std::string& topic) {
  VisibilityMatrix m;
  read_shape(in, m, in.traces._length, topic, "perspecta_msgs/msg/VisibilityMatrix");
  for (std::uint32_t k = 0; k < in.traces._length; ++k) {
    const auto& t = in.traces._buffer[k];
    m.traces.push_back(LineOfSight{t.visible, get3(t.from_k), get3(t.to_k), get3(t.end_k)});
  }
  return m;
}

void fill(perspecta_msgs_msg_dds__SideMatrix_& out, const SideMatrix& m, Arena& arena) {
  out.header.frame_id = const_cast<char*>("camera_link");
  fill_shape(out, m, arena);
  static_assert(sizeof(Side) == 1, "Side is one byte");
  borrow(out.sides, reinterpret_cast<const std::uint8_t*>(m.sides.data()), m.sides.size());
  borrow(out.azimuth_rad, m.azimuth_rad.data(), m.azimuth_rad.size());
}
SideMatrix read(const perspecta_msgs_msg_dds__SideMatrix_& in, const std::string& topic) {
  const std::string type = "perspecta_msgs/msg/SideMatrix";
  SideMatrix m;
  read_shape(in, m, in.sides._length, topic, type);
  if (in.azimuth_rad._length != in.sides._length && in.azimuth_rad._length != 0)
    throw malformed(topic, type, "azimuth_rad has " + std::to_string(in.azimuth_rad._length) + " entries, sides " +
                                     std::to_string(in.sides._length));
  for (std::uint32_t k = 0; k < in.sides._length; ++k) {
    if (in.sides._buffer[k] > 2) throw malformed(topic, type, "side " + std::to_string(in.sides._buffer[k]) + " is not 0, 1 or 2");
    m.sides.push_back(Side(in.sides._buffer[k]));
  }
  m.azimuth_rad = vector_of(in.azimuth_rad);
  return m;
}

// ---- codecs ----

// The message's index field, or -1 for types without one (Trajectory).
template <class M>
auto index_field(const M& m, int) -> decltype(std::int64_t(m.index)) { return m.index; }
template <class M>
std::int64_t index_field(const M&, long) { return -1; }

template <class M, class C, const dds_topic_descriptor_t* Desc>
class OnePartCodec : public Codec {
 public:
  explicit OnePartCodec(std::string ros_type) : parts_{{"", std::move(ros_type), Desc, true}} {}
  std::string_view perspecta_type() const override { return M::kType; }
  const std::vector<Part>& parts() const override { return parts_; }
  void encode(const Message& m, const EncodeOptions&,
              const std::function<void(std::size_t, const void*)>& write) const override {
    Arena arena;
    C c{};
    fill_message(c, static_cast<const M&>(m), arena);
    write(0, &c);
  }
  MessagePtr decode(const std::vector<const void*>& s, const std::string& topic) const override {
    return std::make_shared<M>(read_message(*static_cast<const C*>(s[0]), topic));
  }
  std::int64_t stamp_ns(std::size_t, const void* sample) const override {
    return nanoseconds_of(static_cast<const C*>(sample)->header.stamp);
  }
  std::int64_t index_of(const Message& m) const override { return index_field(static_cast<const M&>(m), 0); }

 protected:
  virtual void fill_message(C& c, const M& m, Arena& arena) const = 0;
  virtual M read_message(const C& c, const std::string& topic) const = 0;

 private:
  std::vector<Part> parts_;
};

#define PERSPECTA_ONE_PART(Name, M, C, RosType)                                           \
  class Name final : public OnePartCodec<M, C, &C##_desc> {                               \
   public:                                                                                \
    Name() : OnePartCodec(RosType) {}                                                     \
                                                                                          \
   protected:                                                                             \
    void fill_message(C& c, const M& m, Arena& arena) const override;                     \
    M read_message(const C& c, const std::string& topic) const override;                  \
  };

PERSPECTA_ONE_PART(HeadPosesCodec, HeadPoses, perspecta_msgs_msg_dds__HeadPoses_, "perspecta_msgs/msg/HeadPoses")
PERSPECTA_ONE_PART(HeadPositionsCodec, HeadPositions, perspecta_msgs_msg_dds__HeadPositions_, "perspecta_msgs/msg/HeadPositions")
PERSPECTA_ONE_PART(ObjectsCodec, Objects, perspecta_msgs_msg_dds__Objects_, "perspecta_msgs/msg/Objects")
PERSPECTA_ONE_PART(VisibilityCodec, VisibilityMatrix, perspecta_msgs_msg_dds__VisibilityMatrix_, "perspecta_msgs/msg/VisibilityMatrix")
PERSPECTA_ONE_PART(SidesCodec, SideMatrix, perspecta_msgs_msg_dds__SideMatrix_, "perspecta_msgs/msg/SideMatrix")
PERSPECTA_ONE_PART(PerceptionCodec, PerceptionMatrix, perspecta_msgs_msg_dds__PerceptionMatrix_, "perspecta_msgs/msg/PerceptionMatrix")
PERSPECTA_ONE_PART(MetricsCodec, Metrics, perspecta_msgs_msg_dds__Metrics_, "perspecta_msgs/msg/Metrics")
PERSPECTA_ONE_PART(TrackCodec, ObjectTrack, perspecta_msgs_msg_dds__Track_, "perspecta_msgs/msg/Track")
PERSPECTA_ONE_PART(SceneTruthCodec, SceneTruth, perspecta_msgs_msg_dds__SceneTruth_, "perspecta_msgs/msg/SceneTruth")

class TrajectoryCodec final
    : public OnePartCodec<Trajectory, perspecta_msgs_msg_dds__Trajectory_, &perspecta_msgs_msg_dds__Trajectory__desc> {
 public:
  TrajectoryCodec() : OnePartCodec("perspecta_msgs/msg/Trajectory") {}

 protected:
  void fill_message(perspecta_msgs_msg_dds__Trajectory_& c, const Trajectory& m, Arena& arena) const override {
    c.name = borrow(m.name);
    borrow_labels(c.dims, m.dims, arena);
    borrow(c.t, m.t.data(), m.t.size());
    c.rows = std::uint32_t(m.samples.rows());
    c.cols = std::uint32_t(m.samples.cols());
    double* s = arena.array<double>(std::size_t(m.samples.size()));
    for (Eigen::Index r = 0; r < m.samples.rows(); ++r)
      for (Eigen::Index k = 0; k < m.samples.cols(); ++k) s[r * m.samples.cols() + k] = m.samples(r, k);
    borrow(c.samples, s, std::size_t(m.samples.size()));
  }
  Trajectory read_message(const perspecta_msgs_msg_dds__Trajectory_& c, const std::string& topic) const override {
    if (std::uint64_t(c.rows) * c.cols != c.samples._length)
      throw malformed(topic, "perspecta_msgs/msg/Trajectory",
                      std::to_string(c.samples._length) + " samples for " + std::to_string(c.rows) + " rows x " +
                          std::to_string(c.cols) + " columns");
    // With no samples, rows x 0 or 0 x cols passes the check above for any count: a bound keeps
    // such a shape from making every consumer loop over billions of empty rows (the dds_sample
    // fuzz target's second finding: 4 billion rows of 0 columns ran past its 10 s limit).
    constexpr std::uint32_t kMaxExtent = 1u << 24;
    if (c.rows > kMaxExtent || c.cols > kMaxExtent)
      throw malformed(topic, "perspecta_msgs/msg/Trajectory",
                      std::to_string(c.rows) + " rows x " + std::to_string(c.cols) + " columns is implausible (at most " +
                          std::to_string(kMaxExtent) + " each)");
    Trajectory m;
    m.name = received_text(c.name);
    m.dims = labels_of(c.dims);
    m.t = vector_of(c.t);
    m.samples.resize(c.rows, c.cols);
    for (std::uint32_t i = 0; i < c.samples._length; ++i) m.samples(i / c.cols, i % c.cols) = c.samples._buffer[i];
    return m;
  }
};

void HeadPosesCodec::fill_message(perspecta_msgs_msg_dds__HeadPoses_& c, const HeadPoses& m, Arena& a) const { fill(c, m, a); }
HeadPoses HeadPosesCodec::read_message(const perspecta_msgs_msg_dds__HeadPoses_& c, const std::string&) const { return read(c); }
void HeadPositionsCodec::fill_message(perspecta_msgs_msg_dds__HeadPositions_& c, const HeadPositions& m, Arena& a) const { fill(c, m, a); }
HeadPositions HeadPositionsCodec::read_message(const perspecta_msgs_msg_dds__HeadPositions_& c, const std::string&) const { return read(c); }
void ObjectsCodec::fill_message(perspecta_msgs_msg_dds__Objects_& c, const Objects& m, Arena& a) const { fill(c, m, a); }
Objects ObjectsCodec::read_message(const perspecta_msgs_msg_dds__Objects_& c, const std::string&) const { return read(c); }
void VisibilityCodec::fill_message(perspecta_msgs_msg_dds__VisibilityMatrix_& c, const VisibilityMatrix& m, Arena& a) const { fill(c, m, a); }
VisibilityMatrix VisibilityCodec::read_message(const perspecta_msgs_msg_dds__VisibilityMatrix_& c, const std::string& t) const { return read(c, t); }
void SidesCodec::fill_message(perspecta_msgs_msg_dds__SideMatrix_& c, const SideMatrix& m, Arena& a) const { fill(c, m, a); }
SideMatrix SidesCodec::read_message(const perspecta_msgs_msg_dds__SideMatrix_& c, const std::string& t) const { return read(c, t); }

void PerceptionCodec::fill_message(perspecta_msgs_msg_dds__PerceptionMatrix_& c, const PerceptionMatrix& m, Arena& a) const {
  c.header.frame_id = const_cast<char*>("camera_link");
  fill_shape(c, m, a);
  auto* e = a.array<perspecta_msgs_msg_dds__PerceptionEntry_>(m.entries.size());
  for (std::size_t k = 0; k < m.entries.size(); ++k) {
    put3(e[k].o_h, m.entries[k].o_H);
    e[k].visible = m.entries[k].visible;
    e[k].side = std::uint8_t(m.entries[k].side);
  }
  borrow(c.entries, e, m.entries.size());
}
PerceptionMatrix PerceptionCodec::read_message(const perspecta_msgs_msg_dds__PerceptionMatrix_& c, const std::string& topic) const {
  const std::string type = "perspecta_msgs/msg/PerceptionMatrix";
  PerceptionMatrix m;
  read_shape(c, m, c.entries._length, topic, type);
  for (std::uint32_t k = 0; k < c.entries._length; ++k) {
    const auto& e = c.entries._buffer[k];
    if (e.side > 2) throw malformed(topic, type, "side " + std::to_string(e.side) + " is not 0, 1 or 2");
    m.entries.push_back(PerceptionEntry{get3(e.o_h), e.visible, Side(e.side)});
  }
  return m;
}

void MetricsCodec::fill_message(perspecta_msgs_msg_dds__Metrics_& c, const Metrics& m, Arena& a) const {
  c.index = m.index;
  auto* v = a.array<perspecta_msgs_msg_dds__MetricValue_>(m.values.size());
  for (std::size_t k = 0; k < m.values.size(); ++k) v[k] = {borrow(m.values[k].first), m.values[k].second};
  borrow(c.values, v, m.values.size());
}
Metrics MetricsCodec::read_message(const perspecta_msgs_msg_dds__Metrics_& c, const std::string&) const {
  Metrics m;
  m.index = c.index;
  for (std::uint32_t k = 0; k < c.values._length; ++k)
    m.values.emplace_back(received_text(c.values._buffer[k].name), c.values._buffer[k].value);
  return m;
}

void TrackCodec::fill_message(perspecta_msgs_msg_dds__Track_& c, const ObjectTrack& m, Arena&) const {
  c.index = m.index;
  c.recording = m.sequence;
  c.valid = m.valid;
  c.box[0] = m.box.x;
  c.box[1] = m.box.y;
  c.box[2] = m.box.width;
  c.box[3] = m.box.height;
  c.point[0] = m.point.x();
  c.point[1] = m.point.y();
  c.score = m.score;
  c.depth_m = m.depth_m;
}
ObjectTrack TrackCodec::read_message(const perspecta_msgs_msg_dds__Track_& c, const std::string&) const {
  ObjectTrack m;
  m.index = c.index;
  m.sequence = c.recording;
  m.valid = c.valid;
  m.box = Rect{c.box[0], c.box[1], c.box[2], c.box[3]};
  m.point = Eigen::Vector2d(c.point[0], c.point[1]);
  m.score = c.score;
  m.depth_m = c.depth_m;
  return m;
}

void SceneTruthCodec::fill_message(perspecta_msgs_msg_dds__SceneTruth_& c, const SceneTruth& m, Arena& a) const {
  c.index = m.index;
  fill(c.heads, m.heads, a);
  fill(c.skeleton, m.skeleton, a);
  fill(c.objects, m.objects, a);
  fill(c.visibility, m.visibility, a);
  fill(c.sides, m.sides, a);
  double* poses = a.array<double>(16 * m.object_poses_K.size());
  for (std::size_t i = 0; i < m.object_poses_K.size(); ++i) put_pose(poses + 16 * i, m.object_poses_K[i]);
  borrow(c.object_poses_k, poses, 16 * m.object_poses_K.size());
  put_pose(c.t_r_k, m.T_R_K);
  put_pose(c.t_w_r, m.T_W_R);
}
SceneTruth SceneTruthCodec::read_message(const perspecta_msgs_msg_dds__SceneTruth_& c, const std::string& topic) const {
  if (c.object_poses_k._length % 16)
    throw malformed(topic, "perspecta_msgs/msg/SceneTruth", "object_poses_k is not a list of 4x4 matrices");
  SceneTruth m;
  m.index = c.index;
  m.heads = read(c.heads);
  m.skeleton = read(c.skeleton);
  m.objects = read(c.objects);
  m.visibility = read(c.visibility, topic);
  m.sides = read(c.sides, topic);
  for (std::uint32_t i = 0; i < c.object_poses_k._length; i += 16) m.object_poses_K.push_back(get_pose(c.object_poses_k._buffer + i));
  m.T_R_K = get_pose(c.t_r_k);
  m.T_W_R = get_pose(c.t_w_r);
  return m;
}

}  // namespace

std::vector<const Codec*> perspecta_msgs_codecs() {
  static const HeadPosesCodec head_poses;
  static const HeadPositionsCodec head_positions;
  static const ObjectsCodec objects;
  static const VisibilityCodec visibility;
  static const SidesCodec sides;
  static const PerceptionCodec perception;
  static const MetricsCodec metrics;
  static const TrackCodec track;
  static const TrajectoryCodec trajectory;
  static const SceneTruthCodec truth;
  return {&head_poses, &head_positions, &objects, &visibility, &sides, &perception, &metrics, &track, &trajectory, &truth};
}

}  // namespace perspecta::dds
