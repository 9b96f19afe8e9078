#include "perspecta/sinks/trajectory_plot.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "perspecta/errors.hpp"

namespace perspecta::sinks {

namespace {

const cv::Scalar kBlack(0, 0, 0), kGrid(228, 228, 228), kDemo(160, 160, 160), kReference(190, 120, 40),
    kResult(40, 40, 215), kWhite(255, 255, 255);
const cv::Scalar kOthers[] = {cv::Scalar(60, 150, 40), cv::Scalar(0, 140, 255), cv::Scalar(150, 60, 150),
                              cv::Scalar(120, 120, 0)};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kShift = 3;  // sub-pixel bits for anti-aliased polylines

struct Style {
  cv::Scalar colour;
  int thickness;
  bool dashed;
};

bool is_angle(const std::string& name) {
  std::string s = name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s == "roll" || s == "pitch" || s == "yaw";
}

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` intervals.
double nice_step(double range, int target) {
  if (!(range > 0)) return 1.0;
  const double raw = range / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_label(double v, double step) {
  const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
  char buf[64];
  if (std::abs(v) < step * 1e-6) v = 0;
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& c, int thick = 1,
          int align = 0 /* 0 left, 1 centre, 2 right */, bool vcentre = false) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, thick, &base);
  cv::Point p = at;
  if (align == 1) p.x -= sz.width / 2;
  if (align == 2) p.x -= sz.width;
  if (vcentre) p.y += sz.height / 2;
  cv::putText(img, s, p, kFont, scale, c, thick, cv::LINE_AA);
}

// Vertical text (for the y-axis label): rendered horizontally, then rotated.
void vertical_text(cv::Mat& img, const std::string& s, cv::Point centre, double scale, const cv::Scalar& c) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, scale, 1, &base);
  cv::Mat tmp(sz.height + base + 4, sz.width + 4, CV_8UC3, kWhite);
  cv::putText(tmp, s, cv::Point(2, sz.height + 1), kFont, scale, c, 1, cv::LINE_AA);
  cv::Mat rot;
  cv::rotate(tmp, rot, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = centre.x - rot.cols / 2, y0 = centre.y - rot.rows / 2;
  const cv::Rect r(x0, y0, rot.cols, rot.rows);
  const cv::Rect inside = r & cv::Rect(0, 0, img.cols, img.rows);
  if (inside.area() <= 0) return;
  rot(cv::Rect(inside.x - x0, inside.y - y0, inside.width, inside.height)).copyTo(img(inside));
}

void draw_polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, const Style& st, const cv::Rect& clip) {
  if (pts.size() < 2) return;
  cv::Mat roi = img(clip);
  auto P = [&](const cv::Point2d& p) {
    return cv::Point(int(std::lround((p.x - clip.x) * (1 << kShift))),
                     int(std::lround((p.y - clip.y) * (1 << kShift))));
  };
  if (!st.dashed) {
    std::vector<cv::Point> q;
    q.reserve(pts.size());
    for (const auto& p : pts) q.push_back(P(p));
    cv::polylines(roi, std::vector<std::vector<cv::Point>>{q}, false, st.colour, st.thickness, cv::LINE_AA, kShift);
    return;
  }
  // Dashes of 8 px on, 5 px off along the curve.
  const double on = 8, off = 5;
  double phase = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i - 1], b = pts[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double s = 0;
    while (s < len) {
      const double period_pos = std::fmod(phase, on + off);
      const bool drawing = period_pos < on;
      const double remaining = drawing ? on - period_pos : on + off - period_pos;
      const double step = std::min(remaining, len - s);
      if (drawing) {
        const cv::Point2d p0 = a + (b - a) * (s / len), p1 = a + (b - a) * ((s + step) / len);
        cv::line(roi, P(p0), P(p1), st.colour, st.thickness, cv::LINE_AA, kShift);
      }
      s += step;
      phase += step;
    }
  }
}

struct Series {
  const Trajectory* t;
  Style style;
};

struct Axis {
  double lo, hi;
};

// Maps data to pixels inside `area`.
struct Frame {
  cv::Rect area;
  Axis x, y;
  cv::Point2d px(double vx, double vy) const {
    return {area.x + (vx - x.lo) / (x.hi - x.lo) * area.width,
            area.y + area.height - (vy - y.lo) / (y.hi - y.lo) * area.height};
  }
};

void draw_axes(cv::Mat& img, const Frame& f, const std::string& xlabel, const std::string& ylabel, double font) {
  const double sx = nice_step(f.x.hi - f.x.lo, std::max(3, f.area.width / 110));
  const double sy = nice_step(f.y.hi - f.y.lo, std::max(3, f.area.height / 80));
  for (double v = std::ceil(f.x.lo / sx) * sx; v <= f.x.hi + 1e-12 * sx; v += sx) {
    const int X = int(std::lround(f.px(v, f.y.lo).x));
    cv::line(img, {X, f.area.y}, {X, f.area.y + f.area.height}, kGrid, 1);
    cv::line(img, {X, f.area.y + f.area.height}, {X, f.area.y + f.area.height + 5}, kBlack, 1);
    text(img, tick_label(v, sx), {X, f.area.y + f.area.height + 20}, font, kBlack, 1, 1);
  }
  for (double v = std::ceil(f.y.lo / sy) * sy; v <= f.y.hi + 1e-12 * sy; v += sy) {
    const int Y = int(std::lround(f.px(f.x.lo, v).y));
    cv::line(img, {f.area.x, Y}, {f.area.x + f.area.width, Y}, kGrid, 1);
    cv::line(img, {f.area.x - 5, Y}, {f.area.x, Y}, kBlack, 1);
    text(img, tick_label(v, sy), {f.area.x - 8, Y}, font, kBlack, 1, 2, true);
  }
  cv::rectangle(img, f.area, kBlack, 1);
  text(img, xlabel, {f.area.x + f.area.width / 2, f.area.y + f.area.height + 42}, font * 1.1, kBlack, 1, 1);
  vertical_text(img, ylabel, {f.area.x - 62, f.area.y + f.area.height / 2}, font * 1.1, kBlack);
}

// Legend entries laid out in rows under the title (outside the axes, so it never hides a
// curve); returns the height used.
int legend_height(const std::vector<std::pair<std::string, Style>>& entries, int width, double font) {
  if (entries.empty()) return 0;
  int x = 10, rows = 1, base = 0;
  for (const auto& e : entries) {
    const int w = 52 + cv::getTextSize(e.first, kFont, font, 1, &base).width + 24;
    if (x + w > width - 10 && x > 10) {
      ++rows;
      x = 10;
    }
    x += w;
  }
  return rows * 22 + 6;
}

void draw_legend(cv::Mat& img, int top, const std::vector<std::pair<std::string, Style>>& entries, double font) {
  int x = 10, y = top + 11, base = 0;
  // Centre each row: measure the rows first.
  std::vector<std::vector<std::size_t>> rows(1);
  std::vector<int> row_width(1, 0);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int w = 52 + cv::getTextSize(entries[i].first, kFont, font, 1, &base).width + 24;
    if (x + w > img.cols - 10 && x > 10) {
      rows.emplace_back();
      row_width.push_back(0);
      x = 10;
    }
    rows.back().push_back(i);
    row_width.back() += w;
    x += w;
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int cx = std::max(10, (img.cols - row_width[r]) / 2);
    for (std::size_t i : rows[r]) {
      draw_polyline(img, {{double(cx), double(y)}, {double(cx + 40), double(y)}}, entries[i].second,
                    cv::Rect(0, 0, img.cols, img.rows));
      text(img, entries[i].first, {cx + 48, y}, font, kBlack, 1, 0, true);
      cx += 52 + cv::getTextSize(entries[i].first, kFont, font, 1, &base).width + 24;
    }
    y += 22;
  }
}

void check_column(const Trajectory& t, int c, const char* what) {
  if (c < 0 || c >= t.samples.cols())
    throw InvalidInput("trajectory plot: " + std::string(what) + " column " + std::to_string(c) +
                       " does not exist in '" + t.name + "' (" + std::to_string(t.samples.cols()) + " columns)");
}

double time_of(const Trajectory& t, Eigen::Index r) {
  return t.t.size() == std::size_t(t.samples.rows()) ? t.t[std::size_t(r)] : double(r);
}

}  // namespace

ColorImage render_trajectory_plot(const TrajectoryPlotData& data, const TrajectoryPlotOptions& o) {
  std::vector<Series> series;
  const Style demo{kDemo, 1, false}, ref{kReference, 1, true}, result{kResult, 3, false};
  for (const auto& d : data.demonstrations) series.push_back({&d, demo});
  for (const auto& r : data.references) series.push_back({&r, ref});
  for (std::size_t i = 0; i < data.others.size(); ++i)
    series.push_back({&data.others[i].second, {kOthers[i % 4], 2, false}});
  if (data.result.samples.rows() > 0) series.push_back({&data.result, result});
  series.erase(std::remove_if(series.begin(), series.end(), [](const Series& s) { return s.t->samples.rows() == 0; }),
               series.end());
  if (series.empty()) throw InvalidInput("trajectory plot: nothing to plot");
  const Trajectory& first = *series.front().t;
  const Eigen::Index D = first.samples.cols();
  for (const auto& s : series)
    if (s.t->samples.cols() != D)
      throw InvalidInput("trajectory plot: '" + s.t->name + "' has " + std::to_string(s.t->samples.cols()) +
                         " columns, '" + first.name + "' has " + std::to_string(D));
  const std::string mode = o.mode == "auto" ? (D == 2 ? "path" : "time") : o.mode;
  if (mode != "path" && mode != "time")
    throw InvalidInput("trajectory plot: mode '" + o.mode + "' is not one of auto, path, time");
  if (o.width < 200 || o.height < 200) throw InvalidInput("trajectory plot: image smaller than 200 x 200");
  const std::vector<std::string>& names = !data.result.dims.empty() ? data.result.dims : first.dims;
  auto column_name = [&](Eigen::Index c) {
    return std::size_t(c) < names.size() ? names[std::size_t(c)] : "column " + std::to_string(c);
  };
  auto value = [&](Eigen::Index c, double v) {
    return is_angle(column_name(c)) && mode == "time" ? v * 180.0 / 3.14159265358979323846 : v * o.unit_scale;
  };
  auto unit_of = [&](Eigen::Index c) {
    return is_angle(column_name(c)) && mode == "time" ? std::string("deg") : o.unit;
  };

  cv::Mat img(o.height, o.width, CV_8UC3, kWhite);
  const double font = 0.45;
  const int title_h = o.title.empty() ? 8 : 40;
  if (!o.title.empty()) {
    double ts = 0.6;  // shrink a long title until it fits
    int base = 0;
    while (ts > 0.3 && cv::getTextSize(o.title, kFont, ts, 1, &base).width > o.width - 20) ts -= 0.02;
    text(img, o.title, {o.width / 2, 28}, ts, kBlack, 1, 1);
  }

  std::vector<std::pair<std::string, Style>> legend;
  if (!data.demonstrations.empty()) legend.emplace_back(o.demonstration_label, demo);
  if (!data.references.empty()) legend.emplace_back(o.reference_label, ref);
  for (std::size_t i = 0; i < data.others.size(); ++i)
    legend.emplace_back(data.others[i].first, Style{kOthers[i % 4], 2, false});
  if (data.result.samples.rows() > 0) legend.emplace_back(o.result_label, result);
  draw_legend(img, title_h, legend, font);
  const int top = title_h + legend_height(legend, o.width, font);

  if (mode == "path") {
    for (const auto& s : series) {
      check_column(*s.t, o.x_column, "x");
      check_column(*s.t, o.y_column, "y");
    }
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& s : series)
      for (Eigen::Index r = 0; r < s.t->samples.rows(); ++r) {
        const double vx = value(o.x_column, s.t->samples(r, o.x_column)),
                     vy = value(o.y_column, s.t->samples(r, o.y_column));
        x0 = std::min(x0, vx);
        x1 = std::max(x1, vx);
        y0 = std::min(y0, vy);
        y1 = std::max(y1, vy);
      }
    const cv::Rect area(90, top + 10, o.width - 90 - 30, o.height - top - 10 - 70);
    double rx = std::max(x1 - x0, 1e-12), ry = std::max(y1 - y0, 1e-12);
    x0 -= 0.06 * rx;
    x1 += 0.06 * rx;
    y0 -= 0.06 * ry;
    y1 += 0.06 * ry;
    // Equal scales on both axes (a shape must not be distorted).
    rx = x1 - x0;
    ry = y1 - y0;
    const double s = std::min(area.width / rx, area.height / ry);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    Frame f{
        area, {cx - area.width / s / 2, cx + area.width / s / 2}, {cy - area.height / s / 2, cy + area.height / s / 2}};
    draw_axes(img, f, column_name(o.x_column) + " [" + o.unit + "]", column_name(o.y_column) + " [" + o.unit + "]",
              font);
    for (const auto& se : series) {
      std::vector<cv::Point2d> pts;
      for (Eigen::Index r = 0; r < se.t->samples.rows(); ++r)
        pts.push_back(
            f.px(value(o.x_column, se.t->samples(r, o.x_column)), value(o.y_column, se.t->samples(r, o.y_column))));
      draw_polyline(img, pts, se.style, area);
      if (se.t == &data.result && !pts.empty()) cv::circle(img, pts.front(), 5, kResult, cv::FILLED, cv::LINE_AA);
    }
  } else {
    const int cols = D <= 3 ? 1 : 2;
    const int rows = int((D + cols - 1) / cols);
    const int pw = (o.width - 10) / cols, ph = (o.height - top - 10) / rows;
    for (Eigen::Index c = 0; c < D; ++c) {
      const int gx = int(c) % cols, gy = int(c) / cols;
      const cv::Rect area(gx * pw + 90, top + gy * ph + 10, pw - 90 - 20, ph - 10 - 58);
      double t0 = 1e300, t1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const auto& s : series)
        for (Eigen::Index r = 0; r < s.t->samples.rows(); ++r) {
          t0 = std::min(t0, time_of(*s.t, r));
          t1 = std::max(t1, time_of(*s.t, r));
          y0 = std::min(y0, value(c, s.t->samples(r, c)));
          y1 = std::max(y1, value(c, s.t->samples(r, c)));
        }
      const double ry = std::max(y1 - y0, 1e-9);
      Frame f{area, {t0, t1 > t0 ? t1 : t0 + 1}, {y0 - 0.08 * ry, y1 + 0.08 * ry}};
      draw_axes(img, f, "time [s]", column_name(c) + " [" + unit_of(c) + "]", font);
      for (const auto& se : series) {
        std::vector<cv::Point2d> pts;
        for (Eigen::Index r = 0; r < se.t->samples.rows(); ++r)
          pts.push_back(f.px(time_of(*se.t, r), value(c, se.t->samples(r, c))));
        draw_polyline(img, pts, se.style, area);
      }
    }
  }
  ColorImage out(o.width, o.height);
  std::copy(img.data, img.data + out.data.size(), out.data.begin());
  return out;
}

void write_trajectory_csv(const std::filesystem::path& file, const Trajectory& t) {
  std::ofstream out(file);
  if (!out) throw InvalidInput(file.string() + ": cannot write CSV");
  out << "t";
  for (Eigen::Index c = 0; c < t.samples.cols(); ++c)
    out << "," << (std::size_t(c) < t.dims.size() ? t.dims[std::size_t(c)] : "c" + std::to_string(c));
  out << "\n";
  char buf[40];
  for (Eigen::Index r = 0; r < t.samples.rows(); ++r) {
    std::snprintf(buf, sizeof buf, "%.17g", time_of(t, r));
    out << buf;
    for (Eigen::Index c = 0; c < t.samples.cols(); ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", t.samples(r, c));
      out << "," << buf;
    }
    out << "\n";
  }
  if (!out) throw InvalidInput(file.string() + ": failed writing CSV");
}

void write_trajectory_yaml(const std::filesystem::path& file, const Trajectory& t) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << t.name;
  e << YAML::Key << "dims" << YAML::Value << YAML::Flow << t.dims;
  e << YAML::Key << "t" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < t.samples.rows(); ++r) e << time_of(t, r);
  e << YAML::EndSeq;
  e << YAML::Key << "samples" << YAML::Value << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < t.samples.rows(); ++r) {
    e << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index c = 0; c < t.samples.cols(); ++c) e << t.samples(r, c);
    e << YAML::EndSeq;
  }
  e << YAML::EndSeq << YAML::EndMap;
  std::ofstream out(file);
  if (!out) throw InvalidInput(file.string() + ": cannot write YAML");
  out << e.c_str() << "\n";
  if (!out) throw InvalidInput(file.string() + ": failed writing YAML");
}

}  // namespace perspecta::sinks
