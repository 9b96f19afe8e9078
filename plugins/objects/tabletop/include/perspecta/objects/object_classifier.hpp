// A small classifier of tabletop clusters learnt from labelled examples (paper A §III-C
// labels objects with a deep network and an SVM on the iCub's eye images; this is the
// markerless depth-camera counterpart: shape and colour features, k nearest neighbours).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace perspecta::objects {

// What a cluster looks like, independent of where it stands.
struct ClusterFeatures {
  double height_m = 0;     // top above the table
  double width_m = 0;      // horizontal extent across the line of sight
  double depth_m = 0;      // horizontal extent along the line of sight (as far as seen)
  std::array<double, 3> mean_bgr{0, 0, 0};   // 0..255
  double value_spread = 0;   // standard deviation of the points' brightness max(b, g, r) / 255

  static constexpr int kSize = 7;
  static const std::array<const char*, kSize>& names();
  // height, the larger and the smaller horizontal extent (rotation invariant), two
  // opponent colour channels and the brightness (in [0, 1]), and the brightness's spread
  // (a striped or checkered object against a uniform board).
  std::array<double, kSize> vector() const;
};

class ObjectClassifier {
 public:
  struct Result {
    std::string label;       // "unknown" when no example is near enough
    double distance = 0;     // to the nearest example, in standardised units
    double confidence = 0;   // share of the k neighbours voting for the label
  };

  int k = 3;
  double max_distance = 3.0;   // beyond this (standardised) distance: unknown

  void add(const std::string& label, const ClusterFeatures& f);
  // Computes the standardisation (mean and spread per feature) from the examples.
  void fit();
  Result classify(const ClusterFeatures& f) const;

  std::size_t size() const { return labels_.size(); }
  std::vector<std::string> classes() const;

  // JSON model file (format "perspecta.tabletop_classifier", version 2: 7 features; version 1
  // had 6, without value_spread).
  void save(const std::filesystem::path& file) const;
  // Throws InvalidInput naming the file and what is wrong.
  static ObjectClassifier load(const std::filesystem::path& file);

 private:
  std::vector<std::string> labels_;
  std::vector<std::array<double, ClusterFeatures::kSize>> x_;
  std::array<double, ClusterFeatures::kSize> mean_{}, scale_{};
  bool fitted_ = false;
};

}  // namespace perspecta::objects
