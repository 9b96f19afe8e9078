// Issue 12: on real clouds every tracer respects the grid-free bounds
// (perspecta/testing/conformance/occlusion_bounds.hpp); the agreement with the point
// oracle at r = ξ/2 is printed for the docs and asserted at its measured level.
#define PERSPECTA_CONFORMANCE_HELPERS_ONLY
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#include "perspecta/sensors/icl_nuim_player.hpp"
#include "perspecta/sensors/pcd_reader.hpp"
#include "perspecta/testing/conformance/occlusion_bounds.hpp"
#include "perspecta/testing/data.hpp"
#ifdef PERSPECTA_HAVE_OCTOMAP_TRACER
#include "perspecta/occlusion/octomap_tracer.hpp"
#endif

using namespace perspecta;
using perspecta::testing::conformance::BoundsReport;
using perspecta::testing::conformance::check_real_cloud_bounds;

namespace {

struct Tracer {
  std::string name;
  std::function<std::unique_ptr<Node>()> make;
  std::map<std::string, ParamValue> params;
};
std::vector<Tracer> tracers() {
  // Random heads have no body and look anywhere: the surface march's body zone and own-head
  // rule are off, as the bounds know only the head clearance.
  const std::map<std::string, ParamValue> grid = {{"leaf_m", ParamValue(0.02)}};
  std::vector<Tracer> t;
  t.push_back({"voxel_traversal", [] { return std::make_unique<occlusion::VoxelTraversalTracer>(); }, grid});
#ifdef PERSPECTA_HAVE_OCTOMAP_TRACER
  t.push_back({"octomap", [] { return std::make_unique<occlusion::OctomapTracer>(); }, grid});
#endif
  t.push_back({"surface_march",
               [] { return std::make_unique<occlusion::SurfaceMarchTracer>(); },
               {{"body_radius_m", ParamValue(0.0)}, {"head_back_angle_deg", ParamValue(180.0)}}});
  return t;
}

// Measured on this code (fixed seeds), per cloud and tracer: the agreement with the point
// oracle (asserted to one point: 1% of 1,000 pairs is 10 pairs, a change of behaviour) and
// the violations of the must-be-occluded bound (asserted exactly). No tracer violates a
// bound. occlusion.surface_march violated the must-be-occluded bound on 2, 4 and 10 lines
// before its through-the-measured-surface rule (31, 30 and 85 before its thickness prior and
// in-pixel crossing test).
struct Measured {
  double agreement;
  int occluded_violations;
};
const std::map<std::string, std::map<std::string, Measured>> kMeasured = {
    {"five_people", {{"voxel_traversal", {0.891, 0}}, {"octomap", {0.891, 0}}, {"surface_march", {0.610, 0}}}},
    {"table_scene_mug", {{"voxel_traversal", {0.881, 0}}, {"octomap", {0.881, 0}}, {"surface_march", {0.707, 0}}}},
    {"icl_nuim", {{"voxel_traversal", {0.882, 0}}, {"octomap", {0.882, 0}}, {"surface_march", {0.788, 0}}}},
};

void check(const std::string& label, const std::vector<PointCloud>& clouds) {
  for (const Tracer& t : tracers()) {
    BoundsReport total;
    for (std::size_t k = 0; k < clouds.size(); ++k) {
      perspecta::testing::conformance::BoundsOptions o;
      o.seed = 2016 + k;
      const BoundsReport r = check_real_cloud_bounds(clouds[k], t.make, t.params, o);
      total.must_visible += r.must_visible, total.must_visible_violations += r.must_visible_violations;
      total.must_occluded += r.must_occluded, total.must_occluded_violations += r.must_occluded_violations;
      total.oracle_pairs += r.oracle_pairs, total.oracle_agree += r.oracle_agree;
      for (const auto& v : r.violations) {
        // The geometry of a violation (lines, cloud frame), to find its cause.
        std::printf("  violation (%s) %s cloud %zu: from (%.3f %.3f %.3f) through (%.3f %.3f %.3f) to (%.3f %.3f %.3f) end (%.3f %.3f %.3f)%s\n",
                    v.must_visible ? "must be visible" : "must be occluded", t.name.c_str(), k, v.from.x(), v.from.y(),
                    v.from.z(), v.through.x(), v.through.y(), v.through.z(), v.to.x(), v.to.y(), v.to.z(), v.end.x(),
                    v.end.y(), v.end.z(), v.unknown ? " unknown" : "");
      }
    }
    // | cloud | tracer | must be visible | violated | must be occluded | violated | oracle pairs | agreement |
    std::printf("| %s | %s | %d | %d | %d | %d | %d | %.1f%% |\n", label.c_str(), t.name.c_str(), total.must_visible,
                total.must_visible_violations, total.must_occluded, total.must_occluded_violations, total.oracle_pairs,
                100.0 * total.oracle_agreement());
    const Measured& m = kMeasured.at(label).at(t.name);
    EXPECT_EQ(total.must_visible_violations, 0) << label << " " << t.name;
    EXPECT_EQ(total.must_occluded_violations, m.occluded_violations) << label << " " << t.name;
    EXPECT_NEAR(total.oracle_agreement(), m.agreement, 0.01) << label << " " << t.name;
  }
}

}  // namespace

TEST(RealCloudBounds, FivePeople) {
  PERSPECTA_REQUIRE_DATA(dir, "pcl-clouds");
  check("five_people", {sensors::load_pcd_cloud(dir / "five_people.pcd")});
}

TEST(RealCloudBounds, TableSceneMug) {
  PERSPECTA_REQUIRE_DATA(dir, "pcl-clouds");
  check("table_scene_mug", {sensors::load_pcd_cloud(dir / "table_scene_mug_stereo_textured.pcd")});
}

TEST(RealCloudBounds, IclNuimFrames) {
  PERSPECTA_REQUIRE_DATA(dir, "icl-nuim-rgbd");
  perspecta::testing::Harness h(std::make_unique<sensors::IclNuimPlayer>(), "camera");
  h.param("folder", ParamValue(dir.string())).open();
  std::vector<PointCloud> clouds;
  for (int k = 0; k < 3 && h.tick(); ++k) clouds.push_back(*h.output<PointCloud>("cloud"));
  ASSERT_EQ(clouds.size(), 3u);
  check("icl_nuim", clouds);
}
