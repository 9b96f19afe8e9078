// spatial.left_right: left / central / right of an object as seen by a person (paper A,
// §V-B, Eq. 13-14).
#pragma once

#include <cmath>

#include "perspecta/errors.hpp"
#include "perspecta/roles/spatial_judge.hpp"

namespace perspecta::spatial {

// Azimuth of a point in a body frame (x forward, y left): positive to the left.
//
// Deviation from the paper: Eq. 13 writes alpha = arctan(o_x / o_y). With x forward and
// y left that angle is 90 degrees for a point straight ahead and its sign flips with o_y,
// so "left if alpha > +theta" would not hold. The azimuth that makes Eq. 13 true as
// written is atan2(o_y, o_x) (DESIGN.md §5), used here.
inline double azimuth(const Eigen::Vector3d& o) { return std::atan2(o.y(), o.x()); }

// Eq. 13 with theta the half-width of the central sector (radians).
//
// Objects behind the person (o_x < 0) are still judged by the sign of the azimuth: an
// object behind and to the left is "left" (|azimuth| > 90 degrees > theta), as a person
// would say when turning their head. Nothing behind is "central".
inline Side side_from_azimuth(double alpha, double theta) {
  if (alpha > theta) return Side::left;
  if (alpha < -theta) return Side::right;
  return Side::central;
}

class LeftRightJudge : public SpatialJudge {
 public:
  Side judge(const Eigen::Vector3d& o_H) const override {
    if (!o_H.allFinite())
      throw InvalidInput("spatial.left_right: an object in a head frame is not finite (NaN head pose or object position)");
    return side_from_azimuth(azimuth(o_H), theta_);
  }
  double theta_rad() const { return theta_; }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

 private:
  double theta_deg_{};   // bound in setup (its default is the declaration)
  double theta_{};       // theta_deg_ in radians, from open
};

}  // namespace perspecta::spatial
