// builtin_interfaces/Time and 4x4 pose arrays.
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Geometry>

namespace perspecta::dds {

template <class Time>
void set_time(Time& t, double seconds) {
  double whole = std::floor(seconds);
  double frac = std::round((seconds - whole) * 1e9);
  if (frac >= 1e9) {
    whole += 1;
    frac -= 1e9;
  }
  t.sec = static_cast<std::int32_t>(whole);
  t.nanosec = static_cast<std::uint32_t>(frac);
}

template <class Time>
double seconds_of(const Time& t) { return double(t.sec) + double(t.nanosec) * 1e-9; }

template <class Time>
std::int64_t nanoseconds_of(const Time& t) { return std::int64_t(t.sec) * 1000000000LL + t.nanosec; }

inline void put_pose(double* out16, const Eigen::Isometry3d& T) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out16[r * 4 + c] = T.matrix()(r, c);
}

inline Eigen::Isometry3d get_pose(const double* in16) {
  Eigen::Isometry3d T;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = in16[r * 4 + c];
  return T;
}

}  // namespace perspecta::dds
