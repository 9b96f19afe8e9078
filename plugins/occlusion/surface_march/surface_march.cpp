#include "perspecta/occlusion/surface_march.hpp"

#include <algorithm>
#include <cmath>

namespace perspecta::occlusion {

namespace {
enum Side : std::int8_t { kNone = 0, kFront = 1, kBehind = 2, kOn = 3 };
}  // namespace

MarchResult march_line(const RangeImage& img, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const SurfaceMarchParams& p, double own_zone_m) {
  MarchResult r;
  r.end = to;
  const Eigen::Vector3d d = to - from;
  const double length = d.stableNorm();   // no overflow for far ends
  if (!from.allFinite() || !to.allFinite() || !std::isfinite(length)) return r;
  const double t_begin = 0.0, t_end = 1.0;
  // Clip to the image's frustum: x >= near and 0 <= u, v < size; each a linear constraint
  // g0 + t g1 >= 0 on the segment.
  const double f = img.focal(), cx = img.cx(), cy = img.cy();
  const double wm = img.width() - 1e-3, hm = img.height() - 1e-3;
  double ta = t_begin, tb = t_end;
  const auto clip = [&](double g0, double g1) {
    if (g1 == 0.0) {
      if (g0 < 0) tb = -1.0;
      return;
    }
    const double t = -g0 / g1;
    if (g1 > 0) ta = std::max(ta, t);
    else tb = std::min(tb, t);
  };
  const auto plane = [&](double a, double b, double c) {   // a x + b y + c z >= 0 along the segment
    clip(a * from.x() + b * from.y() + c * from.z(), a * d.x() + b * d.y() + c * d.z());
  };
  clip(from.x() - img.params().near_m, d.x());
  plane(cx, -f, 0);          // u >= 0
  plane(wm - cx, f, 0);      // u <= width
  plane(cy, 0, -f);          // v >= 0
  plane(hm - cy, 0, f);      // v <= height
  const double judged_m = (t_end - t_begin) * length;
  if (!(tb > ta)) {
    r.unobserved_m = judged_m;
    r.unknown = r.unobserved_m > p.unknown_min_m;
    return r;
  }
  // The exact ends where not clipped (a far end stays precise).
  const Eigen::Vector3d p0 = ta > 0.0 ? Eigen::Vector3d(from + ta * d) : from;
  const Eigen::Vector3d p1 = tb < 1.0 ? Eigen::Vector3d(from + tb * d) : to;
  const double inv0 = 1.0 / p0.x(), inv1 = 1.0 / p1.x();
  const double u0 = cx - f * p0.y() * inv0, v0 = cy - f * p0.z() * inv0;
  const double u1 = cx - f * p1.y() * inv1, v1 = cy - f * p1.z() * inv1;
  const int n = std::max(1, int(std::ceil(std::max(std::abs(u1 - u0), std::abs(v1 - v0)))));
  const double du = (u1 - u0) / n, dv = (v1 - v0) / n, dinv = (inv1 - inv0) / n;
  // The 3D point of image sample σ (perspective-correct: 1/x is linear in the image).
  const auto point = [&](double sigma) {
    const double inv = inv0 + sigma * (inv1 - inv0);
    return Eigen::Vector3d(((1 - sigma) * inv0 * p0 + sigma * inv1 * p1) / inv);
  };
  const int w = img.width(), h = img.height();
  const double zone2 = own_zone_m * own_zone_m;
  // Samples past sigma_zone lie inside the target's zone (1/x is monotonic along the line).
  double sigma_zone = 2.0;
  if (own_zone_m > 0) {
    const double l = std::max(0.0, length - own_zone_m) / length;   // along the segment
    const Eigen::Vector3d z = from + l * d;
    if (z.x() > 0 && inv1 != inv0) sigma_zone = (1.0 / z.x() - inv0) / (inv1 - inv0);
    else if (inv1 == inv0) sigma_zone = tb > ta ? (l - ta) / (tb - ta) : 2.0;
  }
  Side last = kNone;        // the last side the line was confidently on
  bool broken = true;       // the surface is not known continuous since that sample
  float prev_depth = RangeImage::kNone;
  double prev_s = 0.0;      // 1/D - 1/x of the previous measured sample
  int unobserved = 0;
  bool provisional = false;   // a blocking event inside the target's zone, not yet confirmed
  Eigen::Vector3d provisional_end = to;
  const int radius = std::max(0, p.smooth_radius_px);
  for (int k = 0; k <= n; ++k) {
    const double inv = inv0 + k * dinv;
    const int iu = std::clamp(int(u0 + k * du), 0, w - 1), iv = std::clamp(int(v0 + k * dv), 0, h - 1);
    const float raw = img.depth(iu, iv);
    const bool in_zone = double(k) / n > sigma_zone;
    if (raw == RangeImage::kNone) {
      unobserved += !in_zone;
      broken = true;
      prev_depth = raw;
      continue;
    }
    // The local surface (smoothed depth, edge) only where it is used: smoothing on, or a
    // sample behind the pixel's depth within the thickness prior.
    const auto local = [&] {
      const double band = p.jump_const_m + p.jump_quad_per_m * double(raw) * double(raw);
      return img.local(iu, iv, radius, float(band));
    };
    const double D = radius > 0 ? double(local().depth) : double(raw);
    if (prev_depth != RangeImage::kNone) {
      const double jump = std::abs(D - double(prev_depth)), far = std::max(D, double(prev_depth));
      if (jump > p.jump_const_m + p.jump_quad_per_m * far * far) broken = true;
    }
    prev_depth = float(D);
    const double s = 1.0 / inv - D;   // > 0: behind the surface
    const double tau = p.tau_const_m + p.tau_quad_per_m * D * D;
    const Side side = s < -tau ? kFront : s > tau ? kBehind : kOn;
    // A blocking event inside the target's zone may be its own surface: it stands unless
    // the line is seen in front of the measured surface again before the centre (free
    // space between that surface and the target: the surface was not the target's).
    if (side == kFront && provisional) {
      r.visible = false;
      r.end = provisional_end;
      r.samples = k + 1;
      return r;
    }
    if (side == kBehind && s <= tau + p.thickness_m && !local().edge) {
      // Inside the solid the continuous surface bounds (the thickness prior).
      const Eigen::Vector3d at = point(double(k) / n);
      if (!in_zone) {
        r.visible = false;
        r.end = at;
        r.samples = k + 1;
        return r;
      }
      if (!provisional) provisional = true, provisional_end = at;
    } else if (side == kBehind && !in_zone) {
      ++unobserved;
    }
    if (side != kOn) {
      if (last != kNone && side != last && !broken) {
        // Crossed a continuous surface: blocked where the line meets it between the two
        // samples (1/D - 1/x is linear in the image for a flat patch: interpolated there).
        const double sp = 1.0 / D - inv;
        const double a = k == 0 ? 0.0 : std::clamp(prev_s / (prev_s - sp), 0.0, 1.0);
        const Eigen::Vector3d at = point(std::max(0.0, (k - 1 + a) / n));
        if ((at - to).squaredNorm() > zone2) {
          r.visible = false;
          r.end = at;
          r.samples = k + 1;
          return r;
        }
        if (!provisional) provisional = true, provisional_end = at;
      }
      last = side;
      broken = false;
    }
    prev_s = 1.0 / D - inv;
  }
  r.samples = n + 1;
  r.unobserved_m = judged_m - (tb - ta) * length + double(unobserved) / (n + 1) * (tb - ta) * length;
  r.unknown = r.unobserved_m > p.unknown_min_m;
  return r;
}

}  // namespace perspecta::occlusion
