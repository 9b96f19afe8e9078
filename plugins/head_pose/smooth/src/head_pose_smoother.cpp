#include "perspecta/head_pose/head_pose_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

namespace {

// Rotation vector <-> quaternion (exponential and logarithm maps of SO(3)).
Eigen::Quaterniond exp_map(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a));
}
Eigen::Vector3d log_map(const Eigen::Quaterniond& q) {
  Eigen::AngleAxisd aa(q.normalized());
  double a = aa.angle();
  if (a > kPi) a -= 2 * kPi;   // the short way round
  return a * aa.axis();
}

}  // namespace

void AxisCovariance::predict(double dt, double a) {
  Eigen::Matrix2d F;
  F << 1, dt, 0, 1;
  Eigen::Matrix2d Q;
  Q << dt * dt * dt * dt / 4, dt * dt * dt / 2, dt * dt * dt / 2, dt * dt;
  P = F * P * F.transpose() + a * a * Q;
}

Eigen::Vector2d AxisCovariance::update(double r) {
  const double s = P(0, 0) + r;
  const Eigen::Vector2d K = P.col(0) / s;
  const Eigen::Matrix2d I_KH = Eigen::Matrix2d::Identity() - K * Eigen::RowVector2d(1, 0);
  P = I_KH * P * I_KH.transpose() + K * r * K.transpose();   // Joseph form: stays symmetric positive
  return K;
}

HeadPoseSmoother::HeadPoseSmoother(SmootherParams p) : params_(p) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw InvalidInput(std::string("head-pose smoother: ") + name + " must be positive, got " + std::to_string(v));
  };
  positive(p.fps, "fps");
  positive(p.position_noise_m, "position_noise_m");
  positive(p.angle_noise_deg, "angle_noise_deg");
  positive(p.acceleration_m_s2, "acceleration_m_s2");
  positive(p.angular_acceleration_deg_s2, "angular_acceleration_deg_s2");
  positive(p.initial_speed_m_s, "initial_speed_m_s");
  positive(p.initial_rate_deg_s, "initial_rate_deg_s");
  positive(p.gate_m, "gate_m");
  if (p.max_missed < 0) throw InvalidInput("head-pose smoother: max_missed must be >= 0, got " + std::to_string(p.max_missed));
}

void HeadPoseSmoother::predict(HeadTrack& t, double dt) const {
  t.centre_R += dt * t.velocity_R;
  t.q_R_H = (exp_map(dt * t.rate_R) * t.q_R_H).normalized();
  t.position.predict(dt, params_.acceleration_m_s2);
  t.orientation.predict(dt, deg2rad(params_.angular_acceleration_deg_s2));
}

void HeadPoseSmoother::correct(HeadTrack& t, const Eigen::Vector3d& centre_R, const Eigen::Quaterniond& q_R_H) const {
  const Eigen::Vector2d kp = t.position.update(params_.position_noise_m * params_.position_noise_m);
  const Eigen::Vector3d dp = centre_R - t.centre_R;
  t.centre_R += kp[0] * dp;
  t.velocity_R += kp[1] * dp;
  const double sa = deg2rad(params_.angle_noise_deg);
  const Eigen::Vector2d ko = t.orientation.update(sa * sa);
  const Eigen::Vector3d r = log_map(q_R_H * t.q_R_H.conjugate());   // predicted -> measured, R axes
  t.q_R_H = (exp_map(ko[0] * r) * t.q_R_H).normalized();
  t.rate_R += ko[1] * r;
}

HeadTrack HeadPoseSmoother::start(const HeadPose& h, const Eigen::Isometry3d& T_R_K, std::int64_t index) {
  HeadTrack t;
  t.id = next_id_++;
  t.last_index = index;
  t.centre_R = T_R_K * h.centre_K;
  const Eigen::Isometry3d T_R_H = T_R_K * h.T_K_H;
  t.q_R_H = Eigen::Quaterniond(T_R_H.linear()).normalized();
  t.nose_H = T_R_H.linear().transpose() * (T_R_H.translation() - t.centre_R);
  const double sp = params_.position_noise_m, sv = params_.initial_speed_m_s;
  const double sa = deg2rad(params_.angle_noise_deg), sw = deg2rad(params_.initial_rate_deg_s);
  t.position.P << sp * sp, 0, 0, sv * sv;
  t.orientation.P << sa * sa, 0, 0, sw * sw;
  t.confidence = h.confidence;
  return t;
}

HeadPoses HeadPoseSmoother::update(const HeadPoses& in) {
  HeadPoses out;
  out.index = in.index;
  out.T_R_K = in.T_R_K;
  if (started_ && in.index <= last_index_) tracks_.clear();   // a new sequence
  started_ = true;
  last_index_ = in.index;

  for (HeadTrack& t : tracks_) {
    predict(t, double(in.index - t.last_index) / params_.fps);
    t.last_index = in.index;
  }

  // Nearest pairs first within the gate.
  std::vector<Eigen::Vector3d> centres;
  for (const HeadPose& h : in.heads) centres.push_back(in.T_R_K * h.centre_K);
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    for (std::size_t j = 0; j < centres.size(); ++j) {
      if (!centres[j].allFinite()) continue;
      const double d = (tracks_[i].centre_R - centres[j]).norm();
      if (d < params_.gate_m) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> track_of(centres.size(), -1);
  std::vector<bool> track_used(tracks_.size(), false);
  for (const auto& [d, i, j] : pairs) {
    if (track_used[i] || track_of[j] >= 0) continue;
    track_used[i] = true;
    track_of[j] = int(i);
  }
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (!track_used[i]) ++tracks_[i].missed;

  std::vector<int> measured;   // track indices measured this frame
  for (std::size_t j = 0; j < in.heads.size(); ++j) {
    const HeadPose& h = in.heads[j];
    if (!centres[j].allFinite() || !h.T_K_H.matrix().allFinite()) continue;
    if (track_of[j] < 0) {
      tracks_.push_back(start(h, in.T_R_K, in.index));
      measured.push_back(int(tracks_.size()) - 1);
      continue;
    }
    HeadTrack& t = tracks_[std::size_t(track_of[j])];
    const Eigen::Isometry3d T_R_H = in.T_R_K * h.T_K_H;
    correct(t, centres[j], Eigen::Quaterniond(T_R_H.linear()).normalized());
    t.nose_H = T_R_H.linear().transpose() * (T_R_H.translation() - centres[j]);
    t.missed = 0;
    t.confidence = h.confidence;
    measured.push_back(track_of[j]);
  }

  const Eigen::Isometry3d T_K_R = in.T_R_K.inverse();
  for (int i : measured) {
    const HeadTrack& t = tracks_[std::size_t(i)];
    HeadPose h;
    h.id = t.id;
    h.confidence = t.confidence;
    h.centre_K = T_K_R * t.centre_R;
    Eigen::Isometry3d T_R_H = Eigen::Isometry3d::Identity();
    T_R_H.linear() = t.q_R_H.toRotationMatrix();
    T_R_H.translation() = t.centre_R + T_R_H.linear() * t.nose_H;
    h.T_K_H = T_K_R * T_R_H;
    out.heads.push_back(h);
  }
  std::sort(out.heads.begin(), out.heads.end(), [](const HeadPose& a, const HeadPose& b) { return a.id < b.id; });
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const HeadTrack& t) { return t.missed > params_.max_missed; }),
                tracks_.end());
  return out;
}

}  // namespace perspecta::head_pose
