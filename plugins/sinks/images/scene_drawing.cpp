#include "perspecta/sinks/scene_drawing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"

namespace perspecta::sinks {

namespace {

// ---------------------------------------------------------------- drawing helpers

constexpr int kShift = 4;  // fractional bits of the drawing coordinates
const cv::Scalar kVisible(40, 190, 40), kOccluded(40, 40, 230), kTruthDark(30, 30, 30), kWhite(255, 255, 255);

cv::Point fixed(const cv::Point2d& p) {
  const double x = std::clamp(p.x, -1e5, 1e5), y = std::clamp(p.y, -1e5, 1e5);
  return {int(std::lround(x * (1 << kShift))), int(std::lround(y * (1 << kShift)))};
}

cv::Scalar head_colour(int id) {
  static const std::array<cv::Scalar, 6> palette{cv::Scalar(0, 140, 255), cv::Scalar(255, 110, 0),
                                                 cv::Scalar(200, 0, 200), cv::Scalar(0, 200, 230),
                                                 cv::Scalar(160, 160, 0), cv::Scalar(90, 60, 200)};
  return palette[std::size_t(((id % 6) + 6) % 6)];
}

cv::Scalar object_colour(int id) {
  static const std::array<cv::Scalar, 6> palette{cv::Scalar(255, 0, 160), cv::Scalar(0, 220, 255),
                                                 cv::Scalar(255, 200, 0), cv::Scalar(120, 255, 120),
                                                 cv::Scalar(0, 90, 255),  cv::Scalar(255, 120, 200)};
  return palette[std::size_t(((id % 6) + 6) % 6)];
}

// Text with a contrasting outline, readable on any background.
void text(cv::Mat& img, const std::string& s, cv::Point org, double scale, const cv::Scalar& colour, int thick = 1) {
  const double lum = 0.114 * colour[0] + 0.587 * colour[1] + 0.299 * colour[2];
  const cv::Scalar outline = lum > 110 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
  cv::putText(img, s, org, cv::FONT_HERSHEY_SIMPLEX, scale, outline, thick + 2, cv::LINE_AA);
  cv::putText(img, s, org, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thick, cv::LINE_AA);
}

void line(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& c, int thick) {
  cv::line(img, fixed(a), fixed(b), c, thick, cv::LINE_AA, kShift);
}

void dashed(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& c, int thick,
            double dash = 8.0) {
  const cv::Point2d d = b - a;
  const double len = std::hypot(d.x, d.y);
  if (len < 1e-9) return;
  const int n = std::min(2000, int(len / dash));
  for (int k = 0; k <= n; k += 2) {
    const double t0 = k * dash / len, t1 = std::min(1.0, (k + 1) * dash / len);
    line(img, a + d * t0, a + d * t1, c, thick);
  }
}

void arrow(cv::Mat& img, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& c, int thick) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len < 1.0) return;
  cv::arrowedLine(img, fixed(a), fixed(b), c, thick, cv::LINE_AA, kShift, std::min(0.4, 12.0 / len));
}

void circle(cv::Mat& img, const cv::Point2d& c, double r, const cv::Scalar& colour, int thick) {
  cv::circle(img, fixed(c), int(std::lround(std::max(1.0, r) * (1 << kShift))), colour, thick, cv::LINE_AA, kShift);
}

void dashed_circle(cv::Mat& img, const cv::Point2d& c, double r, const cv::Scalar& colour, int thick) {
  const int n = std::max(12, int(2 * kPi * r / 8.0)) & ~1;
  for (int k = 0; k < n; k += 2) {
    const double a0 = 2 * kPi * k / n, a1 = 2 * kPi * (k + 1) / n;
    line(img, c + cv::Point2d(r * std::cos(a0), r * std::sin(a0)), c + cv::Point2d(r * std::cos(a1), r * std::sin(a1)),
         colour, thick);
  }
}

void cross(cv::Mat& img, const cv::Point2d& c, double r, const cv::Scalar& colour, int thick) {
  line(img, c + cv::Point2d(-r, -r), c + cv::Point2d(r, r), colour, thick);
  line(img, c + cv::Point2d(-r, r), c + cv::Point2d(r, -r), colour, thick);
}

void square(cv::Mat& img, const cv::Point2d& c, double r, const cv::Scalar& colour, int thick) {
  const cv::Point2d p[4] = {c + cv::Point2d(-r, -r), c + cv::Point2d(r, -r), c + cv::Point2d(r, r),
                            c + cv::Point2d(-r, r)};
  for (int k = 0; k < 4; ++k) line(img, p[k], p[(k + 1) % 4], colour, thick);
}

// Semi-transparent dark box behind legend text.
void shade(cv::Mat& img, cv::Rect r, double alpha = 0.6, cv::Scalar colour = cv::Scalar(20, 20, 20)) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.empty()) return;
  cv::Mat roi = img(r);
  cv::Mat fill(roi.size(), roi.type(), colour);
  cv::addWeighted(fill, alpha, roi, 1.0 - alpha, 0.0, roi);
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

cv::Mat to_mat(const ColorImage& im) {
  cv::Mat m(im.height, im.width, CV_8UC3);
  for (int v = 0; v < im.height; ++v) std::copy_n(im.row(v), std::size_t(im.width) * 3, m.ptr<std::uint8_t>(v));
  return m;
}

ColorImage from_mat(const cv::Mat& m) {
  ColorImage im(m.cols, m.rows);
  for (int v = 0; v < m.rows; ++v) std::copy_n(m.ptr<std::uint8_t>(v), std::size_t(m.cols) * 3, im.row(v));
  return im;
}

// Which mounting to use when several messages carry one.
Eigen::Isometry3d scene_T_R_K(const SceneInputs& in) {
  if (in.frame) return in.frame->T_R_K;
  if (in.heads) return in.heads->T_R_K;
  if (in.truth) return in.truth->T_R_K;
  if (in.cloud) return in.cloud->T_R_K;
  return Eigen::Isometry3d::Identity();
}

std::string object_name(const Object& o) {
  return (o.label.empty() ? std::string("object") : o.label) + " #" + std::to_string(o.id);
}

// [lo, hi] percentiles of a sample (sorted copy).
std::pair<double, double> percentiles(std::vector<double> v, double lo, double hi) {
  if (v.empty()) return {0, 0};
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))]; };
  return {at(lo), at(hi)};
}

double nice_step(double span, int max_lines) {
  const double candidates[] = {0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 2.5, 5, 10, 20, 25, 50, 100};
  for (double c : candidates)
    if (span / c <= max_lines) return c;
  return 200;
}

// ---------------------------------------------------------------- camera image overlay

class Projector {
 public:
  Projector(const Intrinsics& K, int scale) : K_(K), s_(scale) {}

  // Pixel of a point of K in the (enlarged) picture, if it is in front of the camera.
  std::optional<cv::Point2d> operator()(const Eigen::Vector3d& p_K) const {
    const Eigen::Vector3d o = body_to_optical(p_K);
    if (!(o.z() > kNear) || !o.allFinite()) return std::nullopt;
    return pixel(o);
  }
  // A segment of K clipped to the half-space in front of the camera.
  bool segment(const Eigen::Vector3d& a_K, const Eigen::Vector3d& b_K, cv::Point2d& pa, cv::Point2d& pb) const {
    Eigen::Vector3d a = body_to_optical(a_K), b = body_to_optical(b_K);
    if (!a.allFinite() || !b.allFinite()) return false;
    if (a.z() <= kNear && b.z() <= kNear) return false;
    if (a.z() < kNear) a = a + (b - a) * ((kNear - a.z()) / (b.z() - a.z()));
    if (b.z() < kNear) b = b + (a - b) * ((kNear - b.z()) / (a.z() - b.z()));
    pa = pixel(a);
    pb = pixel(b);
    return true;
  }
  // Picture size (pixels) of a length `r` at the depth of p_K.
  double radius(const Eigen::Vector3d& p_K, double r) const {
    const double z = body_to_optical(p_K).z();
    return z > kNear ? K_.fx * s_ * r / z : 0.0;
  }

 private:
  static constexpr double kNear = 0.05;
  cv::Point2d pixel(const Eigen::Vector3d& o) const {
    const Eigen::Vector2d px = K_.project_optical(o);
    return {(px.x() + 0.5) * s_ - 0.5, (px.y() + 0.5) * s_ - 0.5};
  }
  Intrinsics K_;
  int s_;
};

void draw_heads_on_image(cv::Mat& img, const Projector& P, const HeadPoses& heads, const Eigen::Isometry3d& T_K_Rh,
                         const DrawingOptions& opt, bool truth) {
  (void)T_K_Rh;
  for (const auto& h : heads.heads) {
    const cv::Scalar c = truth ? kWhite : head_colour(h.id);
    const auto centre = P(h.centre_K);
    if (centre) {
      const double r = P.radius(h.centre_K, opt.head_radius_m);
      if (truth)
        dashed_circle(img, *centre, r, c, 1);
      else
        circle(img, *centre, r, c, 2);
    }
    cv::Point2d a, b;
    if (P.segment(h.nose_K(), h.nose_K() + opt.gaze_length_m * h.gaze_K(), a, b)) {
      arrow(img, a, b, c, truth ? 1 : 3);
      if (!truth) cv::circle(img, fixed(a), 4 << kShift, c, cv::FILLED, cv::LINE_AA, kShift);
    }
    if (centre && !truth) {
      const double r = P.radius(h.centre_K, opt.head_radius_m);
      text(img, "H" + std::to_string(h.id), cv::Point(int(centre->x - r), int(centre->y - r - 6)), 0.6, c, 2);
    }
  }
}

}  // namespace

int overlay_scale(int image_width, int min_width_px) {
  if (image_width <= 0) return 1;
  return std::max(1, (min_width_px + image_width - 1) / image_width);
}

ColorImage draw_overlay(const SceneInputs& in, const DrawingOptions& opt) {
  if (!in.frame) return {};
  const RgbdFrame& f = *in.frame;
  const int w = !f.rgb.empty() ? f.rgb.width : f.depth.width, h = !f.rgb.empty() ? f.rgb.height : f.depth.height;
  if (w <= 0 || h <= 0) return {};
  cv::Mat base;
  if (!f.rgb.empty()) {
    base = to_mat(f.rgb);
  } else {
    // Depth as grey (near = bright) so that the overlay has a background.
    base = cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
    float lo = 1e9f, hi = 0;
    for (float z : f.depth.data)
      if (z > 0) lo = std::min(lo, z), hi = std::max(hi, z);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const float z = f.depth.at(u, v);
        if (!(z > 0)) continue;
        const auto g = std::uint8_t(230 - 180 * (hi > lo ? (z - lo) / (hi - lo) : 0.0f));
        base.at<cv::Vec3b>(v, u) = cv::Vec3b(g, g, g);
      }
  }
  const int s = overlay_scale(w, opt.min_width_px);
  cv::Mat img;
  if (s > 1)
    cv::resize(base, img, cv::Size(w * s, h * s), 0, 0, cv::INTER_NEAREST);
  else
    img = base;
  Intrinsics K = f.intrinsics;
  const Projector P(K, s);
  const Eigen::Isometry3d T_K_R = f.T_R_K.inverse();

  // Lines of sight: green reaches the object, red is blocked (x) and dashed beyond.
  if (in.visibility)
    for (const auto& t : in.visibility->traces) {
      cv::Point2d a, b;
      if (P.segment(t.from_K, t.visible ? t.to_K : t.end_K, a, b)) line(img, a, b, t.visible ? kVisible : kOccluded, 2);
      if (!t.visible) {
        if (P.segment(t.end_K, t.to_K, a, b)) dashed(img, a, b, kOccluded, 1);
        if (const auto e = P(t.end_K)) cross(img, *e, 6, kOccluded, 2);
      }
    }
  if (in.truth) draw_heads_on_image(img, P, in.truth->heads, T_K_R, opt, true);
  if (in.heads) draw_heads_on_image(img, P, *in.heads, T_K_R, opt, false);
  // Objects (robot frame) and their side labels.
  std::vector<std::pair<int, cv::Point2d>> object_px;  // object id -> label anchor
  if (in.objects)
    for (const auto& o : in.objects->objects) {
      const Eigen::Vector3d p = T_K_R * o.position_R;
      const auto px = P(p);
      if (!px) continue;
      const cv::Scalar c = object_colour(o.id);
      circle(img, *px, std::max(5.0, P.radius(p, o.radius)), c, 2);
      cv::circle(img, fixed(*px), 4 << kShift, c, cv::FILLED, cv::LINE_AA, kShift);
      text(img, object_name(o), cv::Point(int(px->x) + 10, int(px->y) - 8), 0.55, c, 1);
      object_px.emplace_back(o.id, *px);
    }
  if (in.truth) {
    const Eigen::Isometry3d T_K_Rt = in.truth->T_R_K.inverse();
    for (const auto& o : in.truth->objects.objects) {
      const auto px = P(T_K_Rt * o.position_R);
      if (!px) continue;
      square(img, *px, 8, kWhite, 1);
      if (!in.objects) text(img, object_name(o) + " (truth)", cv::Point(int(px->x) + 10, int(px->y) - 8), 0.5, kWhite);
    }
  }
  if (in.sides) {
    const SideMatrix& m = *in.sides;
    for (int i = 0; i < m.objects; ++i) {
      const int oid = i < int(m.object_ids.size()) ? m.object_ids[std::size_t(i)] : i;
      auto it = std::find_if(object_px.begin(), object_px.end(), [&](const auto& e) { return e.first == oid; });
      if (it == object_px.end()) continue;
      for (int j = 0; j < m.heads; ++j) {
        const int hid = j < int(m.head_ids.size()) ? m.head_ids[std::size_t(j)] : j;
        const std::size_t k = std::size_t(j) * std::size_t(m.objects) + std::size_t(i);
        if (k >= m.sides.size()) continue;
        text(img, "H" + std::to_string(hid) + ": " + std::string(to_string(m.sides[k])),
             cv::Point(int(it->second.x) + 10, int(it->second.y) + 14 + 18 * j), 0.5, head_colour(hid), 1);
      }
    }
  }

  // Legend in a band below the picture (nothing of the scene is covered).
  std::vector<std::pair<std::string, cv::Scalar>> rows;
  rows.emplace_back("frame " + std::to_string(f.index) + ",  t = " + fmt("%.3f s", f.stamp), kWhite);
  if (in.heads || in.truth)
    rows.emplace_back("circle = head, arrow = gaze (" + fmt("%.2g m", opt.gaze_length_m) + ")", kWhite);
  if (in.visibility) {
    rows.emplace_back("line of sight: visible", kVisible);
    rows.emplace_back("line of sight: occluded (x = blocked)", kOccluded);
  }
  if (in.sides) rows.emplace_back("Hn: left / central / right for head n", kWhite);
  if (in.truth) rows.emplace_back("white dashed / squares = ground truth", kWhite);
  int widest = 0;
  for (const auto& r : rows) {
    int baseline = 0;
    widest = std::max(widest, cv::getTextSize(r.first, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline).width);
  }
  const int columns = 2 * (widest + 30) <= img.cols ? 2 : 1, lh = 20;
  const int band = 10 + lh * int((rows.size() + columns - 1) / columns);
  cv::Mat out(img.rows + band, img.cols, CV_8UC3, cv::Scalar(30, 30, 30));
  img.copyTo(out(cv::Rect(0, 0, img.cols, img.rows)));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int col = int(r) % columns, row = int(r) / columns;
    text(out, rows[r].first, cv::Point(10 + col * (img.cols / columns), img.rows + 20 + lh * row), 0.5, rows[r].second,
         1);
  }
  img = out;
  return from_mat(img);
}

// ---------------------------------------------------------------- depth

ColorImage draw_depth(const RgbdFrame& f, const DrawingOptions& opt) {
  const DepthImage& d = f.depth;
  if (d.empty()) return {};
  double lo = 0, hi = 0;
  if (opt.depth_range_m.size() == 2 && opt.depth_range_m[1] > opt.depth_range_m[0]) {
    lo = opt.depth_range_m[0];
    hi = opt.depth_range_m[1];
  } else {
    std::vector<double> valid;
    valid.reserve(d.data.size() / 4 + 1);
    for (std::size_t i = 0; i < d.data.size(); i += 4)
      if (d.data[i] > 0 && std::isfinite(d.data[i])) valid.push_back(d.data[i]);
    const auto [p2, p98] = percentiles(valid, 0.02, 0.98);
    lo = std::floor(p2 * 10) / 10;
    hi = std::ceil(p98 * 10) / 10;
    if (hi - lo < 0.1) hi = lo + 0.1;
  }
  cv::Mat grey(d.height, d.width, CV_8UC1), mask(d.height, d.width, CV_8UC1);
  for (int v = 0; v < d.height; ++v)
    for (int u = 0; u < d.width; ++u) {
      const float z = d.at(u, v);
      const bool ok = z > 0 && std::isfinite(z);
      mask.at<std::uint8_t>(v, u) = ok ? 255 : 0;
      grey.at<std::uint8_t>(v, u) = ok ? std::uint8_t(std::clamp((z - lo) / (hi - lo), 0.0, 1.0) * 255.0 + 0.5) : 0;
    }
  cv::Mat coloured;
  cv::applyColorMap(grey, coloured, cv::COLORMAP_TURBO);
  coloured.setTo(cv::Scalar(0, 0, 0), mask == 0);
  const int s = overlay_scale(d.width, opt.min_width_px);
  cv::Mat big;
  if (s > 1)
    cv::resize(coloured, big, cv::Size(d.width * s, d.height * s), 0, 0, cv::INTER_NEAREST);
  else
    big = coloured;
  // Colour bar with labels on the right.
  const int bar_w = 24, pad = 80;
  cv::Mat img(big.rows, big.cols + pad, CV_8UC3, cv::Scalar(40, 40, 40));
  big.copyTo(img(cv::Rect(0, 0, big.cols, big.rows)));
  const int top = 30, bottom = big.rows - 20, x0 = big.cols + 10;
  if (bottom > top + 10) {
    cv::Mat ramp(bottom - top, 1, CV_8UC1);
    for (int r = 0; r < ramp.rows; ++r)
      ramp.at<std::uint8_t>(r) = std::uint8_t(255 - 255 * r / std::max(1, ramp.rows - 1));
    cv::Mat ramp_c;
    cv::applyColorMap(ramp, ramp_c, cv::COLORMAP_TURBO);
    cv::resize(ramp_c, ramp_c, cv::Size(bar_w, ramp.rows), 0, 0, cv::INTER_NEAREST);
    ramp_c.copyTo(img(cv::Rect(x0, top, bar_w, ramp.rows)));
    const double step = nice_step(hi - lo, 8);
    for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9; t += step) {
      const int y = bottom - 1 - int(std::lround((t - lo) / (hi - lo) * (ramp.rows - 1)));
      cv::line(img, cv::Point(x0 + bar_w, y), cv::Point(x0 + bar_w + 5, y), kWhite, 1);
      text(img, fmt(step < 0.1 ? "%.2f" : "%.1f", t), cv::Point(x0 + bar_w + 8, y + 5), 0.42, kWhite, 1);
    }
    text(img, "m", cv::Point(x0 + 4, top - 10), 0.5, kWhite, 1);
  }
  shade(img, cv::Rect(4, 4, 330, 26));
  text(img, "depth, frame " + std::to_string(f.index) + " (black = no depth)", cv::Point(10, 22), 0.5, kWhite, 1);
  return from_mat(img);
}

// ---------------------------------------------------------------- top-down

namespace {

struct Plot {
  double x_max = 0, y_max = 0, scale = 1;  // metres -> pixels
  int left = 0, top = 0, size = 0;
  cv::Point2d operator()(const Eigen::Vector3d& p_R) const {
    return {left + (y_max - p_R.y()) * scale, top + (x_max - p_R.x()) * scale};
  }
};

}  // namespace

ColorImage draw_topdown(const SceneInputs& in, const DrawingOptions& opt) {
  const Eigen::Isometry3d T_R_K = scene_T_R_K(in);
  // Cloud points in R (subsampled evenly).
  std::vector<Eigen::Vector3d> cloud_R;
  if (in.cloud && !in.cloud->points.empty()) {
    std::optional<Eigen::Isometry3d> T_R_C;
    if (in.cloud->frame == "K")
      T_R_C = in.cloud->T_R_K;
    else if (in.cloud->frame == "R")
      T_R_C = Eigen::Isometry3d::Identity();
    else if (in.cloud->frame == "W" && in.frame && in.frame->has_world_pose)
      T_R_C = in.frame->T_W_R.inverse();
    if (T_R_C) {
      const std::size_t n = in.cloud->points.size();
      const std::size_t step = std::max<std::size_t>(1, n / std::size_t(std::max(1, opt.cloud_points_max)));
      for (std::size_t i = 0; i < n; i += step)
        if (in.cloud->points[i].allFinite()) cloud_R.push_back(*T_R_C * in.cloud->points[i].cast<double>());
    }
  }
  // The things the plot must show.
  std::vector<Eigen::Vector3d> key{Eigen::Vector3d::Zero(), T_R_K.translation()};
  auto add_heads = [&](const HeadPoses& hp) {
    for (const auto& h : hp.heads) {
      key.push_back(hp.T_R_K * h.centre_K);
      key.push_back(hp.T_R_K * (h.nose_K() + opt.gaze_length_m * h.gaze_K()));
    }
  };
  if (in.heads) add_heads(*in.heads);
  if (in.truth) add_heads(in.truth->heads);
  if (in.objects)
    for (const auto& o : in.objects->objects) key.push_back(o.position_R);
  if (in.truth)
    for (const auto& o : in.truth->objects.objects) key.push_back(o.position_R);
  if (in.visibility)
    for (const auto& t : in.visibility->traces) {
      key.push_back(T_R_K * t.from_K);
      key.push_back(T_R_K * t.to_K);
    }
  if (!in.heads && !in.objects && !in.truth && !in.visibility && cloud_R.empty() && !in.frame) return {};

  double x_min, x_max, y_min, y_max;
  if (opt.topdown_extent_m.size() == 4 && opt.topdown_extent_m[1] > opt.topdown_extent_m[0] &&
      opt.topdown_extent_m[3] > opt.topdown_extent_m[2]) {
    x_min = opt.topdown_extent_m[0], x_max = opt.topdown_extent_m[1];
    y_min = opt.topdown_extent_m[2], y_max = opt.topdown_extent_m[3];
  } else {
    x_min = y_min = 1e18;
    x_max = y_max = -1e18;
    auto grow = [&](double x, double y) {
      x_min = std::min(x_min, x), x_max = std::max(x_max, x), y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    };
    for (const auto& p : key)
      if (p.allFinite()) grow(p.x(), p.y());
    if (!cloud_R.empty()) {
      std::vector<double> xs, ys;
      for (const auto& p : cloud_R) xs.push_back(p.x()), ys.push_back(p.y());
      const auto [xl, xh] = percentiles(xs, 0.02, 0.98);
      const auto [yl, yh] = percentiles(ys, 0.02, 0.98);
      grow(xl, yl);
      grow(xh, yh);
    }
    const double margin = 0.3;
    x_min -= margin, x_max += margin, y_min -= margin, y_max += margin;
    const double span = std::max({x_max - x_min, y_max - y_min, 1.5});
    const double xc = (x_min + x_max) / 2, yc = (y_min + y_max) / 2;
    x_min = xc - span / 2, x_max = xc + span / 2, y_min = yc - span / 2, y_max = yc + span / 2;
  }
  Plot P;
  P.size = std::max(200, opt.topdown_size_px);
  P.left = 60;
  P.top = 40;
  P.scale = P.size / std::max(x_max - x_min, y_max - y_min);
  P.x_max = x_max;
  P.y_max = y_max;
  const int legend_h = 70;
  cv::Mat img(P.top + P.size + 40 + legend_h, P.left + P.size + 20, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(P.left, P.top, P.size, P.size);
  cv::rectangle(img, area, cv::Scalar(120, 120, 120), 1);

  // Grid every `step` metres, labelled on the axes.
  const double step = nice_step(std::max(x_max - x_min, y_max - y_min), 10);
  const cv::Scalar grid(225, 225, 225), label(70, 70, 70);
  for (double x = std::ceil(x_min / step) * step; x <= x_max + 1e-9; x += step) {
    const double r = P(Eigen::Vector3d(x, 0, 0)).y;
    cv::line(img, cv::Point(P.left, int(r)), cv::Point(P.left + P.size, int(r)),
             std::fabs(x) < 1e-9 ? cv::Scalar(170, 170, 170) : grid, 1);
    cv::putText(img, fmt("%.4g", std::fabs(x) < 1e-9 ? 0.0 : x), cv::Point(8, int(r) + 4), cv::FONT_HERSHEY_SIMPLEX,
                0.4, label, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(y_min / step) * step; y <= y_max + 1e-9; y += step) {
    const double c = P(Eigen::Vector3d(0, y, 0)).x;
    cv::line(img, cv::Point(int(c), P.top), cv::Point(int(c), P.top + P.size),
             std::fabs(y) < 1e-9 ? cv::Scalar(170, 170, 170) : grid, 1);
    cv::putText(img, fmt("%.4g", std::fabs(y) < 1e-9 ? 0.0 : y), cv::Point(int(c) - 12, P.top + P.size + 16),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, label, 1, cv::LINE_AA);
  }
  cv::putText(img, "x forward (m)", cv::Point(8, P.top - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45, label, 1, cv::LINE_AA);
  cv::putText(img, "y left (m)", cv::Point(P.left + P.size / 2 - 30, P.top + P.size + 34), cv::FONT_HERSHEY_SIMPLEX,
              0.45, label, 1, cv::LINE_AA);
  cv::putText(img, "top-down view, robot frame R   (grid " + fmt("%.3g", step) + " m)", cv::Point(P.left + 90, 24),
              cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);

  cv::Mat plot = img(area);
  auto in_plot = [&](const cv::Point2d& p) { return p - cv::Point2d(P.left, P.top); };

  // Cloud: colours by height (turbo, lightened by a third of white), drawn first.
  if (!cloud_R.empty()) {
    std::vector<double> zs;
    for (const auto& p : cloud_R) zs.push_back(p.z());
    auto [zl, zh] = percentiles(zs, 0.02, 0.98);
    if (zh - zl < 0.05) zh = zl + 0.05;
    cv::Mat ramp(256, 1, CV_8UC1), lut;
    for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(i) = std::uint8_t(i);
    cv::applyColorMap(ramp, lut, cv::COLORMAP_TURBO);
    // Sparse clouds get 2x2 dots so that surfaces read as surfaces.
    const int dot = cloud_R.size() * 20 < std::size_t(plot.cols) * std::size_t(plot.rows) ? 2 : 1;
    for (const auto& p : cloud_R) {
      const cv::Point2d q = in_plot(P(p));
      const int u = int(q.x), v = int(q.y);
      const int k = int(std::clamp((p.z() - zl) / (zh - zl), 0.0, 1.0) * 255);
      const cv::Vec3b c = lut.at<cv::Vec3b>(k);
      const cv::Vec3b light(std::uint8_t((2 * c[0] + 255) / 3), std::uint8_t((2 * c[1] + 255) / 3),
                            std::uint8_t((2 * c[2] + 255) / 3));
      for (int dv = 0; dv < dot; ++dv)
        for (int du = 0; du < dot; ++du)
          if (u + du >= 0 && v + dv >= 0 && u + du < plot.cols && v + dv < plot.rows)
            plot.at<cv::Vec3b>(v + dv, u + du) = light;
    }
  }
  // Robot root axes and the camera with its field of view.
  {
    const cv::Point2d o = in_plot(P(Eigen::Vector3d::Zero()));
    arrow(plot, o, in_plot(P(Eigen::Vector3d(0.3, 0, 0))), cv::Scalar(0, 0, 200), 2);
    arrow(plot, o, in_plot(P(Eigen::Vector3d(0, 0.3, 0))), cv::Scalar(0, 160, 0), 2);
    text(plot, "R", cv::Point(int(o.x) + 6, int(o.y) + 16), 0.5, cv::Scalar(0, 0, 0), 1);
    const Eigen::Vector3d cam = T_R_K.translation();
    const cv::Point2d c = in_plot(P(cam));
    const double reach = 0.35 * (x_max - x_min);
    if (in.frame && in.frame->intrinsics.fx > 0) {
      const Intrinsics& K = in.frame->intrinsics;
      const Eigen::Vector3d left_edge(1.0, K.cx / K.fx, 0.0), right_edge(1.0, -(K.width - 1 - K.cx) / K.fx, 0.0);
      for (const auto& e : {left_edge, right_edge}) {
        Eigen::Vector3d d = T_R_K.linear() * e.normalized();
        d.z() = 0;
        if (d.norm() > 1e-6) dashed(plot, c, in_plot(P(cam + reach * d.normalized())), cv::Scalar(150, 150, 150), 1);
      }
    }
    Eigen::Vector3d axis = T_R_K.linear().col(0);
    axis.z() = 0;
    if (axis.norm() > 1e-6) arrow(plot, c, in_plot(P(cam + 0.2 * axis.normalized())), cv::Scalar(60, 60, 60), 2);
    cv::circle(plot, fixed(c), 5 << kShift, cv::Scalar(60, 60, 60), cv::FILLED, cv::LINE_AA, kShift);
    text(plot, "camera", cv::Point(int(c.x) + 8, int(c.y) - 8), 0.45, cv::Scalar(60, 60, 60), 1);
  }
  // Lines of sight.
  if (in.visibility)
    for (const auto& t : in.visibility->traces) {
      const cv::Point2d a = in_plot(P(T_R_K * t.from_K)), e = in_plot(P(T_R_K * t.end_K)),
                        b = in_plot(P(T_R_K * t.to_K));
      if (t.visible) {
        line(plot, a, b, kVisible, 2);
      } else {
        line(plot, a, e, kOccluded, 2);
        dashed(plot, e, b, kOccluded, 1);
        cross(plot, e, 5, kOccluded, 2);
      }
    }
  // Objects (and truth objects as squares).
  const double px_per_m = P.scale;
  if (in.truth)
    for (const auto& o : in.truth->objects.objects) {
      const cv::Point2d p = in_plot(P(o.position_R));
      square(plot, p, std::max(6.0, o.radius * px_per_m), kTruthDark, 1);
      if (!in.objects) text(plot, object_name(o) + " (truth)", cv::Point(int(p.x) + 9, int(p.y) - 7), 0.45, kTruthDark);
    }
  if (in.objects)
    for (const auto& o : in.objects->objects) {
      const cv::Point2d p = in_plot(P(o.position_R));
      const cv::Scalar c = object_colour(o.id);
      cv::circle(plot, fixed(p), int(std::max(5.0, o.radius * px_per_m) * (1 << kShift)), c, cv::FILLED, cv::LINE_AA,
                 kShift);
      circle(plot, p, std::max(5.0, o.radius * px_per_m), cv::Scalar(0, 0, 0), 1);
      text(plot, object_name(o), cv::Point(int(p.x) + 9, int(p.y) - 7), 0.5, c, 1);
    }
  // Heads: circle at the centre, gaze arrow from the nose projected onto the floor plane.
  auto draw_heads = [&](const HeadPoses& hp, bool truth) {
    for (const auto& h : hp.heads) {
      const cv::Scalar c = truth ? kTruthDark : head_colour(h.id);
      const cv::Point2d centre = in_plot(P(hp.T_R_K * h.centre_K));
      const Eigen::Vector3d nose = hp.T_R_K * h.nose_K();
      Eigen::Vector3d g = hp.T_R_K.linear() * h.gaze_K();
      g.z() = 0;
      const double r = std::max(4.0, opt.head_radius_m * px_per_m);
      if (truth) {
        dashed_circle(plot, centre, r, c, 1);
      } else {
        cv::circle(plot, fixed(centre), int(r * (1 << kShift)), c, cv::FILLED, cv::LINE_AA, kShift);
        circle(plot, centre, r, cv::Scalar(0, 0, 0), 1);
      }
      if (g.norm() > 1e-6)
        arrow(plot, in_plot(P(nose)), in_plot(P(nose + opt.gaze_length_m * g.normalized())), c, truth ? 1 : 2);
      if (!truth)
        text(plot, "H" + std::to_string(h.id), cv::Point(int(centre.x - r), int(centre.y - r - 5)), 0.55, c, 2);
    }
  };
  if (in.truth) draw_heads(in.truth->heads, true);
  if (in.heads) draw_heads(*in.heads, false);

  // Legend below the plot.
  int lx = P.left, ly = P.top + P.size + 58;
  auto item = [&](const std::string& s, const cv::Scalar& c, int kind) {
    const cv::Point2d p(lx + 8, ly - 5);
    if (kind == 0) cv::circle(img, fixed(p), 6 << kShift, c, cv::FILLED, cv::LINE_AA, kShift);
    if (kind == 1) line(img, p - cv::Point2d(8, 0), p + cv::Point2d(8, 0), c, 2);
    if (kind == 2) square(img, p, 6, c, 1);
    cv::putText(img, s, cv::Point(lx + 22, ly), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    int baseline = 0;
    lx += 32 + cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width;
    if (lx > img.cols - 180) lx = P.left, ly += 20;
  };
  if (in.heads) item("head, arrow = gaze", head_colour(in.heads->heads.empty() ? 0 : in.heads->heads[0].id), 0);
  if (in.objects) item("object", object_colour(0), 0);
  if (in.visibility) {
    item("visible", kVisible, 1);
    item("occluded", kOccluded, 1);
  }
  if (in.truth) item("ground truth", kTruthDark, 2);
  if (!cloud_R.empty()) item("cloud (colour = height)", cv::Scalar(200, 200, 170), 0);
  return from_mat(img);
}

std::string safe_file_name(const std::string& name) {
  std::string s;
  for (char ch : name) s += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
  return s.empty() ? std::string("image") : s;
}

}  // namespace perspecta::sinks
