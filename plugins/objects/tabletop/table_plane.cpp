#include "perspecta/objects/table_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Dense>

#include "perspecta/geometry.hpp"

namespace perspecta::objects {

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Least-squares z = a x + b y + c over the points within `d` of `plane` (all, first time).
bool fit_plane(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3d& plane, double d, Eigen::Vector3d& out,
               std::size_t& n) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  n = 0;
  // The sums of u u^T and u z for u = (x, y, 1), element by element in point order (the
  // symmetric half and the products with 1 are not computed twice).
  double xx = 0, xy = 0, x1 = 0, yy = 0, y1 = 0, xz = 0, yz = 0, z1 = 0;
  for (const auto& p : pts) {
    const double r = p.z() - (plane.x() * p.x() + plane.y() * p.y() + plane.z());
    if (std::abs(r) > d) continue;
    const double x = p.x(), y = p.y(), z = p.z();
    xx += x * x, xy += x * y, x1 += x, yy += y * y, y1 += y;
    xz += x * z, yz += y * z, z1 += z;
    ++n;
  }
  A << xx, xy, x1, xy, yy, y1, x1, y1, double(n);
  b << xz, yz, z1;
  if (n < 3) return false;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success) return false;
  out = ldlt.solve(b);
  return out.allFinite();
}
}  // namespace

bool TablePlane::inside(const Eigen::Vector2d& xy, double margin) const {
  if (hull.size() < 3) return false;
  const bool lengths = edge_length.size() == hull.size();
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d& a = hull[k];
    const Eigen::Vector2d& b = hull[k + 1 < hull.size() ? k + 1 : 0];
    const double len = lengths ? edge_length[k] : (b - a).norm();
    if (cross(a, b, xy) < -margin * len) return false;   // farther than margin outside this edge
  }
  return true;
}

double hull_width(const std::vector<Eigen::Vector2d>& hull) {
  if (hull.size() < 3) return 0;
  double width = 1e300;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d& a = hull[k];
    const Eigen::Vector2d& b = hull[(k + 1) % hull.size()];
    const double len = (b - a).norm();
    if (len <= 0) continue;
    double far = 0;
    for (const auto& q : hull) far = std::max(far, std::abs(cross(a, b, q)) / len);
    width = std::min(width, far);
  }
  return width;
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

TablePlane find_table_plane(const std::vector<Eigen::Vector3f>& pts, const TablePlaneOptions& o) {
  TablePlane t;
  // 1. The densest height window (width 2 x plane_distance) of the band's histogram.
  const double bin = o.plane_distance_m / 3;
  const int bins = int(std::ceil((o.z_max_m - o.z_min_m) / bin)) + 1;
  if (bins <= 0) return t;
  std::vector<int> hist(std::size_t(bins), 0);
  for (const auto& p : pts)
    if (p.z() >= o.z_min_m && p.z() <= o.z_max_m) ++hist[std::size_t((p.z() - o.z_min_m) / bin)];
  const int w = 6;   // 2 x plane_distance
  int best = -1, best_count = 0, run = 0;
  for (int k = 0; k < bins; ++k) {
    run += hist[std::size_t(k)] - (k >= w ? hist[std::size_t(k - w)] : 0);
    if (run > best_count) best_count = run, best = k;
  }
  if (best < 0 || best_count < o.min_points) return t;
  const double z0 = o.z_min_m + (best + 1 - w / 2.0) * bin;

  // 2. Least squares on the window's points, then again on the fitted plane's inliers.
  Eigen::Vector3d plane(0, 0, z0), fitted;
  std::size_t n = 0;
  for (int pass = 0; pass < 2; ++pass) {
    if (!fit_plane(pts, plane, o.plane_distance_m, fitted, n)) return t;
    plane = fitted;
  }
  const double tilt = std::atan(std::hypot(plane.x(), plane.y()));
  if (tilt > deg2rad(o.max_tilt_deg)) return t;

  // 3. The inliers' largest 8-connected part on a grid (a wall or body slice at the table's
  // height is not the table), and the convex hull of its cells' corners.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  std::vector<Eigen::Vector2d> in;
  in.reserve(n);
  for (const auto& p : pts) {
    const double r = p.z() - (plane.x() * p.x() + plane.y() * p.y() + plane.z());
    if (std::abs(r) > o.plane_distance_m) continue;
    in.emplace_back(p.x(), p.y());
    lo = lo.cwiseMin(in.back()), hi = hi.cwiseMax(in.back());
  }
  const int gx = int((hi.x() - lo.x()) / o.cell_m) + 1, gy = int((hi.y() - lo.y()) / o.cell_m) + 1;
  if (gx <= 0 || gy <= 0 || double(gx) * gy > 4e7) return t;
  std::vector<int> count(std::size_t(gx) * gy, 0), label(std::size_t(gx) * gy, -1);
  auto cell_of = [&](const Eigen::Vector2d& q) {
    return std::size_t(int((q.y() - lo.y()) / o.cell_m)) * gx + std::size_t(int((q.x() - lo.x()) / o.cell_m));
  };
  for (const auto& q : in) ++count[cell_of(q)];
  int best_label = -1;
  long best_points = 0;
  std::vector<std::size_t> stack;
  int labels = 0;
  for (std::size_t c0 = 0; c0 < count.size(); ++c0) {
    if (!count[c0] || label[c0] >= 0) continue;
    long sum = 0;
    stack.assign(1, c0);
    label[c0] = labels;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      sum += count[c];
      const int cx = int(c % std::size_t(gx)), cy = int(c / std::size_t(gx));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= gx || y >= gy) continue;
          const std::size_t k = std::size_t(y) * gx + std::size_t(x);
          if (count[k] && label[k] < 0) label[k] = labels, stack.push_back(k);
        }
    }
    if (sum > best_points) best_points = sum, best_label = labels;
    ++labels;
  }
  if (best_points < o.min_points) return t;
  // The hull of the cells' corners: a cell whose 8 neighbours all belong to the part adds no
  // corner the neighbours do not add, so only the part's border cells are taken.
  const auto in_part = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < gx && y < gy && label[std::size_t(y) * gx + std::size_t(x)] == best_label;
  };
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t c = 0; c < label.size(); ++c) {
    if (label[c] != best_label) continue;
    const int cx = int(c % std::size_t(gx)), cy = int(c / std::size_t(gx));
    bool border = false;
    for (int dy = -1; dy <= 1 && !border; ++dy)
      for (int dx = -1; dx <= 1 && !border; ++dx) border = !in_part(cx + dx, cy + dy);
    if (!border) continue;
    const Eigen::Vector2d p0 = lo + o.cell_m * Eigen::Vector2d(double(c % std::size_t(gx)), double(c / std::size_t(gx)));
    corners.push_back(p0);
    corners.push_back(p0 + Eigen::Vector2d(o.cell_m, 0));
    corners.push_back(p0 + Eigen::Vector2d(0, o.cell_m));
    corners.push_back(p0 + Eigen::Vector2d(o.cell_m, o.cell_m));
  }
  t.hull = convex_hull(std::move(corners));
  if (t.hull.size() < 3) return t;
  // A table has an extent in both directions: a horizontal slice of a wall (a strip of the
  // band's height, as dense as a table when the camera faces a wall) is not one.
  if (hull_width(t.hull) < o.min_width_m) return t;
  t.found = true;
  t.edge_length.resize(t.hull.size());
  for (std::size_t k = 0; k < t.hull.size(); ++k)
    t.edge_length[k] = (t.hull[k + 1 < t.hull.size() ? k + 1 : 0] - t.hull[k]).norm();
  t.coeff = plane;
  t.points = std::size_t(best_points);
  return t;
}

}  // namespace perspecta::objects
