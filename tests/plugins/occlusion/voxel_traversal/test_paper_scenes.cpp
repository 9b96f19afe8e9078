// Acceptance (paper A §VI-B, Fig. 6): in the three scenarios the objects visible to the
// subject are inferred correctly with the depth noise on, by every tracer.
#include <map>

#include <gtest/gtest.h>

#include "perspecta/occlusion/voxel_traversal_tracer.hpp"
#include "perspecta/synthetic/synthetic_world_node.hpp"
#include "perspecta/testing/harness.hpp"
#ifdef PERSPECTA_HAVE_OCTOMAP_TRACER
#include "perspecta/occlusion/octomap_tracer.hpp"
#endif
#ifdef PERSPECTA_HAVE_FOV_TRACER
#include "perspecta/occlusion/field_of_view_tracer.hpp"
#endif
#ifdef PERSPECTA_HAVE_SURFACE_MARCH
#include "perspecta/occlusion/surface_march_tracer.hpp"
#endif

using namespace perspecta;

namespace {

std::string scene(const std::string& name) { return std::string(PERSPECTA_SOURCE_DIR) + "/configs/scenes/" + name; }

struct Frames {
  std::vector<std::shared_ptr<const PointCloud>> clouds;
  std::vector<std::shared_ptr<const SceneTruth>> truths;
};

// Renders `n` frames of a scene (noise on or off) through the sensor node.
Frames render(const std::string& file, int n, bool noise, std::uint64_t seed = 1) {
  perspecta::testing::Harness h(std::make_unique<synthetic::SyntheticWorldNode>(), "camera");
  h.param("scene", ParamValue(file)).param("frames", n).param("noise", ParamValue(noise)).seed(seed).open();
  Frames f;
  while (h.tick()) {
    f.clouds.push_back(h.output<PointCloud>("cloud"));
    f.truths.push_back(h.output<SceneTruth>("truth"));
  }
  return f;
}

using Factory = std::function<std::unique_ptr<Node>()>;
std::vector<std::pair<std::string, Factory>> tracers() {
  std::vector<std::pair<std::string, Factory>> t;
  t.emplace_back("voxel_traversal", [] { return std::make_unique<occlusion::VoxelTraversalTracer>(); });
#ifdef PERSPECTA_HAVE_OCTOMAP_TRACER
  t.emplace_back("octomap", [] { return std::make_unique<occlusion::OctomapTracer>(); });
#endif
#ifdef PERSPECTA_HAVE_FOV_TRACER
  t.emplace_back("field_of_view", [] { return std::make_unique<occlusion::FieldOfViewTracer>(); });
#endif
#ifdef PERSPECTA_HAVE_SURFACE_MARCH
  // Fig. 6c (the clock 11 cm in front of its board, inside the clock's own zone) holds since
  // crossings inside the zone stay provisional until free space is seen before the centre.
  t.emplace_back("surface_march", [] { return std::make_unique<occlusion::SurfaceMarchTracer>(); });
#endif
  return t;
}

// Runs a tracer on rendered frames with the true heads and objects.
std::vector<std::shared_ptr<const VisibilityMatrix>> trace(const Factory& make, const Frames& f,
                                                           std::map<std::string, ParamValue> params = {}) {
  perspecta::testing::Harness h(make(), "tracer");
  for (const auto& [k, v] : params) h.param(k, v);
  h.open();
  std::vector<std::shared_ptr<const VisibilityMatrix>> out;
  for (std::size_t k = 0; k < f.clouds.size(); ++k) {
    h.push("cloud", f.clouds[k]);
    h.push("heads", std::make_shared<HeadPoses>(f.truths[k]->heads));
    h.push("objects", std::make_shared<Objects>(f.truths[k]->objects));
    h.tick();
    out.push_back(h.output<VisibilityMatrix>("visibility"));
  }
  return out;
}

std::string visible_labels(const VisibilityMatrix& m, int j) {
  std::string s;
  for (int i = 0; i < m.objects; ++i)
    if (m.visible(j, i)) s += (s.empty() ? "" : ",") + m.object_labels[std::size_t(i)];
  return s;
}

}  // namespace

class Figure6 : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(Figure6, VisibleObjectsAreInferredWithNoise) {
  const auto& [file, expected] = GetParam();
  const Frames f = render(scene(file), 5, /*noise=*/true, 7);
  ASSERT_EQ(f.clouds.size(), 5u);
  // The scene's truth says what the paper's figure shows.
  EXPECT_EQ(visible_labels(f.truths[0]->visibility, 0), expected);
  for (const auto& [name, make] : tracers()) {
    const auto S = trace(make, f);
    for (std::size_t k = 0; k < S.size(); ++k) {
      ASSERT_TRUE(S[k]);
      EXPECT_EQ(visible_labels(*S[k], 0), expected) << name << ", frame " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, Figure6,
                         ::testing::Values(std::make_tuple("fig6a_all_visible.yaml", "pen,joystick,clock"),
                                           std::make_tuple("fig6b_one_hidden.yaml", "joystick,clock"),
                                           std::make_tuple("fig6c_two_hidden.yaml", "joystick")),
                         [](const auto& info) {
                           return std::get<0>(info.param).substr(0, std::get<0>(info.param).find('_'));
                         });

// The accuracy table over every tracer (paper, demo and 100 generated scenes, all frames)
// is tests/plugins/occlusion/accuracy/test_accuracy_table.cpp.
