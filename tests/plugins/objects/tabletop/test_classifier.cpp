#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/objects/object_classifier.hpp"

using namespace perspecta::objects;

namespace {
ClusterFeatures f(double h, double w, double d, double b, double g, double r) {
  ClusterFeatures x;
  x.height_m = h;
  x.width_m = w;
  x.depth_m = d;
  x.mean_bgr = {b, g, r};
  return x;
}
ObjectClassifier trained() {
  ObjectClassifier c;
  for (int i = 0; i < 5; ++i) {
    const double e = 0.002 * i;
    c.add("cup", f(0.10 + e, 0.08, 0.08, 20, 120, 240));
    c.add("bottle", f(0.22 + e, 0.07, 0.07, 30, 160, 30));
    c.add("book", f(0.04 + e, 0.22, 0.15, 200, 60, 40));
  }
  c.fit();
  return c;
}
}  // namespace

TEST(ObjectClassifier, LabelsByShapeAndColour) {
  const ObjectClassifier c = trained();
  EXPECT_EQ(c.classify(f(0.105, 0.08, 0.07, 25, 125, 235)).label, "cup");
  EXPECT_EQ(c.classify(f(0.21, 0.07, 0.06, 30, 150, 40)).label, "bottle");
  // Rotation invariant: long and short sides swapped.
  EXPECT_EQ(c.classify(f(0.045, 0.15, 0.22, 200, 60, 40)).label, "book");
  const auto r = c.classify(f(0.10, 0.08, 0.08, 20, 120, 240));
  EXPECT_DOUBLE_EQ(r.confidence, 1.0);
  EXPECT_EQ(c.classes(), (std::vector<std::string>{"book", "bottle", "cup"}));
}

TEST(ObjectClassifier, FarFromEveryExampleIsUnknown) {
  const ObjectClassifier c = trained();
  EXPECT_EQ(c.classify(f(0.35, 0.40, 0.03, 128, 128, 128)).label, "unknown");
}

TEST(ObjectClassifier, SavesAndLoads) {
  const auto file = std::filesystem::temp_directory_path() / "perspecta_tabletop_model.json";
  ObjectClassifier c = trained();
  c.k = 5;
  c.save(file);
  const ObjectClassifier d = ObjectClassifier::load(file);
  EXPECT_EQ(d.k, 5);
  EXPECT_EQ(d.size(), c.size());
  const auto q = f(0.2, 0.07, 0.07, 30, 150, 40);
  EXPECT_EQ(d.classify(q).label, c.classify(q).label);
  EXPECT_DOUBLE_EQ(d.classify(q).distance, c.classify(q).distance);
}

TEST(ObjectClassifier, BadModelFilesAreReportedByName) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_THROW(ObjectClassifier::load(dir / "does_not_exist.json"), perspecta::InvalidInput);
  const auto bad = dir / "perspecta_tabletop_bad.json";
  std::ofstream(bad) << "{ not json";
  try {
    ObjectClassifier::load(bad);
    FAIL();
  } catch (const perspecta::InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("perspecta_tabletop_bad.json"), std::string::npos);
  }
  std::ofstream(bad, std::ios::trunc) << R"({"format": "perspecta.tabletop_classifier", "version": 2, "k": 3,
    "max_distance": 3, "mean": [0, 0], "scale": [1, 1], "examples": []})";
  EXPECT_THROW(ObjectClassifier::load(bad), perspecta::InvalidInput);
  std::ofstream(bad, std::ios::trunc) << R"({"format": "something.else", "version": 1})";
  EXPECT_THROW(ObjectClassifier::load(bad), perspecta::InvalidInput);
  ObjectClassifier empty;
  EXPECT_THROW(empty.fit(), perspecta::InvalidInput);
}
