#include "perspecta/occlusion/surface_march.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    // Most segments lie inside the frustum: t = -g0 / g1 is then <= 0 where g1 > 0 (ta >= 0
    // stays) or >= 1 where g1 < 0 (tb <= 1 stays), decided without the division (exactly:
    // the quotient is rounded correctly, -g0 / g1 >= 1 iff g0 >= -g1).
    if (g1 > 0 ? g0 >= 0 : g0 >= -g1) return;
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
  // 1/D - 1/x of the previous measured sample, prev_s(), kept as its two terms: the
  // division only where a crossing uses it.
  double prev_D = std::numeric_limits<double>::infinity(), prev_inv = 0.0;
  const auto prev_s = [&] { return 1.0 / prev_D - prev_inv; };
  int unobserved = 0;
  bool provisional = false;   // a blocking event inside the target's zone, not yet confirmed
  Eigen::Vector3d provisional_end = to;
  const int radius = std::max(0, p.smooth_radius_px);
  // The line stops at `at` (sample k).
  const auto blocked = [&](const Eigen::Vector3d& at, int k) {
    r.visible = false;
    r.end = at;
    r.samples = k + 1;
    return r;
  };
  // A blocking event at `at`: final outside the target's zone; inside it, provisional
  // (the first one is kept). True when final.
  const auto event = [&](const Eigen::Vector3d& at, bool in_zone) {
    if (!in_zone) return true;
    if (!provisional) provisional = true, provisional_end = at;
    return false;
  };
  const auto pixel_u = [&](int k) { return std::clamp(int(u0 + k * du), 0, w - 1); };
  const auto pixel_v = [&](int k) { return std::clamp(int(v0 + k * dv), 0, h - 1); };
  // The noise band's front limit g(D) = D - τ(D); concave, so over a block's depths
  // [nearest, farthest] it is least at one of the two. Its back limit D + τ(D) grows with D.
  const auto tau_of = [&](double D) { return RangeImage::noise_band(p.tau_const_m, p.tau_quad_per_m, D); };
  const auto front_limit = [&](double D) { return D - tau_of(D); };
  const double inv_du = du != 0 ? 1.0 / du : 0.0, inv_dv = dv != 0 ? 1.0 / dv : 0.0;
  const int exit_u = du > 0 ? 1 : 0, exit_v = dv > 0 ? 1 : 0;   // a block's far face along u, v: + 1
  int tried[RangeImage::kLevels][2];   // per level, the block of the last attempt
  for (auto& t : tried) t[0] = t[1] = -1;
  const double k_zone = sigma_zone * n;   // samples past it lie in the target's zone
  // Through the measured surface: the points of a pixel span the depths [depth, back]
  // (within the noise band of the nearest); the line passes through that measured patch
  // where, inside the pixel, its depth lies in the span, with no noise band around it: a
  // line through a measured point meets it. x is monotonic and 1/x, u and v are linear in
  // the sample index t. The line is inside the pixel of sample k only for t in (k - 1,
  // k + 1) (one pixel per sample along the major axis); between samples k - 1 and k it
  // may cross one more pixel, a corner of the two samples' pixels, when both u and v
  // change: every pixel it crosses is checked once. `hit`: the first t in [ta, tb] where
  // the line is inside pixel (pu, pv) at a depth of its span, or -1; [xlo, xhi] bounds the
  // line's depth there, widened by a millionth for rounding.
  const auto hit = [&](int pu, int pv, double ta, double tb, double xlo, double xhi) -> double {
    const RangeImage::Pixel px = img.pixel(pu, pv);
    if (px.back < xlo || px.depth > xhi) return -1.0;   // no point (back 0), or all in front of or behind the line
    const float Db = px.back, Dn = px.depth;
    double t0 = std::max(0.0, ta), t1 = std::min(double(n), tb);
    const auto within = [&](double a, double b) {   // a <= t <= b, either order
      t0 = std::max(t0, std::min(a, b)), t1 = std::min(t1, std::max(a, b));
    };
    // A millionth of the depth and a thousandth of a pixel of rounding allowed.
    if (dinv != 0) within((1.0 / (double(Db) * (1 + 1e-6)) - inv0) / dinv, (1.0 / (double(Dn) * (1 - 1e-6)) - inv0) / dinv);
    const auto axis = [&](double c0, double dc, int pc) {
      if (dc != 0) within((pc - 1e-3 - c0) / dc, (pc + 1 + 1e-3 - c0) / dc);
      else if (!(c0 > pc - 1e-3 && c0 < pc + 1 + 1e-3)) t1 = t0 - 1;
    };
    axis(u0, du, pu);
    axis(v0, dv, pv);
    return t0 <= t1 ? t0 : -1.0;
  };
  // The line's depth at sample t (beyond the far end of the camera's frustum: infinite).
  const auto depth_at = [&](double t) {
    const double w = inv0 + t * dinv;
    return w > 0 ? 1.0 / w : std::numeric_limits<double>::infinity();
  };
  double x_prev = depth_at(-1), x_cur = depth_at(0);   // the line's depth at samples k - 1, k
  int prev_u = pixel_u(0), prev_v = pixel_v(0);
  // Samples j in [k0, k1] outside the target's zone (j <= k_zone).
  const auto outside_zone = [&](int k0, int k1) {
    const double lim = std::min(k_zone, double(k1));
    return lim >= k0 ? int(std::floor(lim)) - k0 + 1 : 0;
  };
  // Tries to skip from sample k (its corners with k - 1 already judged) to the last sample
  // in block b (2^shift pixels square) that holds pixel (iu, iv); on success the state is
  // that after the run's last sample, k that sample (the loop goes on after it).
  // The image's blocks carry the limits for its own noise band: read where τ is that band.
  const bool own_band = p.tau_const_m == img.params().band_const_m && p.tau_quad_per_m == img.params().band_quad_per_m;
  const auto skip = [&](const RangeImage::Tile& b, const RangeImage::Limits& lim, int shift, int& k, int& iu, int& iv) {
    // The sides the run may be on, first from the line's depth at k - 1 alone (the run's
    // depths over [k - 1, ke + 1] below include it): most attempts fail here, cheaply.
    const bool none = b.nearest == RangeImage::kNone;   // no measurement in the block
    double front = 0, back = 0;
    if (!none) {
      if (own_band) {
        front = lim.front, back = lim.back;
      } else {
        front = std::min(front_limit(b.nearest), front_limit(b.farthest));
        back = double(b.farthest) + tau_of(b.farthest);
      }
      const bool may_front = last != kBehind && x_prev * (1 + 1e-6) < front;
      const bool may_behind = last != kFront && x_prev * (1 - 1e-6) - back > p.thickness_m;
      if (!may_front && !may_behind) return false;
    }
    const int bu = iu >> shift, bv = iv >> shift, B = 1 << shift;
    double kf = n;   // the last sample in the block (or one before it): from its faces, checked
    if (du != 0) kf = std::min(kf, ((bu + exit_u) * B - u0) * inv_du);   // the face the line leaves by
    if (dv != 0) kf = std::min(kf, ((bv + exit_v) * B - v0) * inv_dv);
    int ke = std::clamp(int(kf), k, n);
    // The pixel of sample ke_px, kept from the test (the state after the run reads it).
    int ke_px = -1, ue = 0, ve = 0;
    const auto inside = [&](int kk) {
      ke_px = kk, ue = pixel_u(kk), ve = pixel_v(kk);
      return (ue >> shift) == bu && (ve >> shift) == bv;
    };
    while (ke > k && !inside(ke)) --ke;   // rounding at the block's face: at most a step or two
    if (ke <= k) return false;
    // x is monotonic along the line (and so is its rounding); the in-pixel test looks half
    // a sample and the pixels of the run one sample beyond its ends: the line's depths over
    // [k - 1, ke + 1] bound both.
    const double xa = x_prev;   // depth_at(k - 1)
    if (!none && dinv < 0 && last != kBehind && !(depth_at(ke + 1.0) * (1 + 1e-6) < front)) {
      // A receding line in front of the block's depths up to some sample only: the run ends
      // before the line's depth reaches the limit (1/x is linear in t: solved, then checked).
      const double t_limit = (1.0 / (front / (1 + 1e-6)) - inv0) / dinv;   // depth_at(t) < limit for t < t_limit
      if (t_limit < ke + 1.0) ke = std::max(k, int(std::ceil(t_limit)) - 2);
      while (ke > k && !(depth_at(ke + 1.0) * (1 + 1e-6) < front)) --ke;
      if (ke <= k) return false;
    }
    const double xb = depth_at(ke + 1.0);
    const double reach = std::max(xa, xb), near = std::min(xa, xb);
    Side run;   // the side every measured sample of the run is on
    if (none) {
      run = kNone;
    } else if (last != kBehind && reach * (1 + 1e-6) < front) {
      // In front of the noise band of every depth (rules 1-3 see only front samples) and of
      // every pixel's nearest point (rule 4), also for a band of zero.
      run = kFront;
    } else if (last != kFront && near * (1 - 1e-6) - back > std::max(p.thickness_m, 0.5 * reach * reach * std::abs(dinv))) {
      // Behind every depth by more than τ + the thickness prior (no solid) and more than the
      // line's depth range in a pixel (no in-pixel meeting, rule 3); behind every span's
      // back (rule 4). b.farthest bounds the depths and backs, D + τ(D) grows with D.
      run = kBehind;
    } else {
      return false;
    }
    // The state after the run: that of its last measured sample, holes after it breaking
    // the surface; holes count as unobserved, and so does every sample of a run behind.
    int last_measured = -1;
    if (b.holes || run == kNone) {
      int holes = 0;
      // A sample's pixel coordinates are monotonic in its index (products and sums of
      // doubles round monotonically, so does the truncation): when both ends of the run are
      // inside the image unclamped, so is every sample between them, and the walk reads
      // the depths without clamping.
      const int ua = int(u0 + k * du), ub = int(u0 + ke * du), va = int(v0 + k * dv), vb = int(v0 + ke * dv);
      if (std::min(ua, ub) >= 0 && std::max(ua, ub) < w && std::min(va, vb) >= 0 && std::max(va, vb) < h) {
        const std::uint8_t* const measured = img.measured();   // a quarter of the depths' bytes
        const std::size_t W = std::size_t(w);
        double kd = k;   // kk as a double, exactly (counted, not converted per sample)
        for (int kk = k; kk <= ke; ++kk, kd += 1.0)
          if (measured[std::size_t(int(v0 + kd * dv)) * W + std::size_t(int(u0 + kd * du))] == 0)
            holes += kd <= k_zone;
          else
            last_measured = kk;
      } else {
        for (int kk = k; kk <= ke; ++kk)
          if (img.depth(pixel_u(kk), pixel_v(kk)) == RangeImage::kNone) holes += kk <= k_zone;
          else last_measured = kk;
      }
      if (run != kBehind) unobserved += holes;
    } else {
      last_measured = ke;
    }
    if (run == kBehind) unobserved += outside_zone(k, ke);
    if (ke_px != ke) ke_px = ke, ue = pixel_u(ke), ve = pixel_v(ke);
    if (last_measured >= 0) {
      const float raw = last_measured == ke ? img.depth(ue, ve) : img.depth(pixel_u(last_measured), pixel_v(last_measured));
      last = run;
      prev_depth = raw;
      prev_D = double(raw), prev_inv = inv0 + last_measured * dinv;
      broken = last_measured != ke;
      if (broken) prev_depth = RangeImage::kNone;
    } else {
      broken = true;
      prev_depth = RangeImage::kNone;
    }
    k = ke;
    iu = ue, iv = ve;
    x_prev = depth_at(k), x_cur = xb;
    prev_u = iu, prev_v = iv;
    return true;
  };
  const bool skipping = p.skip_empty && radius == 0;
  for (int k = 0; k <= n; ++k) {
    double inv = inv0 + k * dinv;
    int iu = pixel_u(k), iv = pixel_v(k);
    const double x = x_cur;
    // Outside the target's zone only: inside it the line touching a surface is the
    // target's own surface or a neighbour's, which the rules below tell apart.
    const bool judge_points = k - 1 < k_zone;
    if (judge_points && k > 0 && prev_u != iu && prev_v != iv) {   // the corners between k - 1 and k
      const double lo = std::min(x_prev, x) * (1 - 1e-6), hi = std::max(x_prev, x) * (1 + 1e-6);
      double t = hit(prev_u, iv, k - 1, k, lo, hi);
      if (t < 0) t = hit(iu, prev_v, k - 1, k, lo, hi);
      if (t >= 0 && t <= k_zone) return blocked(point(t / n), k);
    }
    // Empty-space skipping (exact: the answers are the sample-by-sample ones). A run of
    // samples inside one block of pixels (32 pixels square; where that fails, 16, 8, then 4)
    // changes nothing but the state at its last sample when every sample and every pixel
    // it crosses is (a) in front of the noise band of every depth of the block, or (b)
    // behind every depth and span of the block by more than the band and the thickness
    // prior (deep in the camera's shadow: each sample is unobserved), or (c) the block has
    // no measurement at all. Pixels without a measurement count as unobserved in front too
    // (walked). Nothing is skipped while a blocking event is provisional; smoothing reads
    // pixels outside the block: no skipping then.
    // The line's pixels are monotonic in u and v, so it never returns to a block it left:
    // when the finest block was tried, so were the coarser ones that hold it.
    constexpr int kFinest = RangeImage::kLevels - 1, kFinestShift = RangeImage::block_shift(kFinest);
    if (skipping && !provisional &&
        !((iu >> kFinestShift) == tried[kFinest][0] && (iv >> kFinestShift) == tried[kFinest][1])) {
      bool skipped = false;
      for (int l = 0; l < RangeImage::kLevels && !skipped; ++l) {
        const int sh = RangeImage::block_shift(l);
        if ((iu >> sh) == tried[l][0] && (iv >> sh) == tried[l][1]) continue;
        tried[l][0] = iu >> sh, tried[l][1] = iv >> sh;   // one attempt per block
        skipped = skip(img.block(l, iu, iv), img.limits(l, iu, iv), sh, k, iu, iv);
      }
      if (skipped) continue;
    }
    const double x_next = depth_at(k + 1);
    if (judge_points) {   // the pixel of sample k, all of it
      const double t = hit(iu, iv, k - 1, k + 1, std::min(x_prev, x_next) * (1 - 1e-6), std::max(x_prev, x_next) * (1 + 1e-6));
      if (t >= 0 && t <= k_zone) return blocked(point(t / n), k);
    }
    x_prev = x, x_cur = x_next;
    prev_u = iu, prev_v = iv;
    const float raw = img.depth(iu, iv);
    const bool in_zone = k > k_zone;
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
    const double s = x - D;   // > 0: behind the surface
    const double tau = p.tau_const_m + p.tau_quad_per_m * D * D;
    const Side side = s < -tau ? kFront : s > tau ? kBehind : kOn;
    // A line running nearly along the camera's ray changes depth by more than the noise
    // band within one pixel (half a sample: x² |Δ(1/x)| / 2): it passes through the
    // measured point inside the pixel when that depth lies in its range there.
    const double half_step = 0.5 * x * x * std::abs(dinv);
    if (half_step > tau && std::abs(s) <= tau + half_step) {
      // Where the line's depth equals the measured one (1/x is linear in the image).
      const double sigma = inv1 != inv0 ? std::clamp((1.0 / D - inv0) / (inv1 - inv0), (k - 0.5) / n, (k + 0.5) / n)
                                        : double(k) / n;
      const Eigen::Vector3d at = point(std::clamp(sigma, 0.0, 1.0));
      if (event(at, in_zone)) return blocked(at, k);
    }
    // A blocking event inside the target's zone may be its own surface: it stands unless
    // the line is seen in front of the measured surface again before the centre (free
    // space between that surface and the target: the surface was not the target's).
    // Confidently in front: beyond the band widened by the pixel's depth range, so that a
    // line still approaching the surface it touched does not confirm it.
    if (provisional && s < -(tau + half_step)) return blocked(provisional_end, k);
    if (side == kBehind && s <= tau + p.thickness_m && !local().edge) {
      // Inside the solid the continuous surface bounds (the thickness prior).
      const Eigen::Vector3d at = point(double(k) / n);
      if (event(at, in_zone)) return blocked(at, k);
    } else if (side == kBehind && !in_zone) {
      ++unobserved;
    }
    if (side == kOn && last == kBehind && !in_zone) {
      // Out of the camera's shadow onto a measured surface point: the line meets that
      // surface there (at a silhouette too, where no continuous crossing is seen).
      return blocked(point(double(k) / n), k);
    }
    if (side != kOn) {
      if (last != kNone && side != last && !broken) {
        // Crossed a continuous surface: blocked where the line meets it between the two
        // samples (1/D - 1/x is linear in the image for a flat patch: interpolated there).
        const double sp = 1.0 / D - inv;
        const double a = k == 0 ? 0.0 : std::clamp(prev_s() / (prev_s() - sp), 0.0, 1.0);
        const Eigen::Vector3d at = point(std::max(0.0, (k - 1 + a) / n));
        if (event(at, (at - to).squaredNorm() <= zone2)) return blocked(at, k);
      }
      last = side;
      broken = false;
    }
    prev_D = D, prev_inv = inv;
  }
  r.samples = n + 1;
  r.unobserved_m = judged_m - (tb - ta) * length + double(unobserved) / (n + 1) * (tb - ta) * length;
  r.unknown = r.unobserved_m > p.unknown_min_m;
  return r;
}

}  // namespace perspecta::occlusion
