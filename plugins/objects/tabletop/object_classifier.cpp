#include "perspecta/objects/object_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "perspecta/errors.hpp"

namespace perspecta::objects {

const std::array<const char*, ClusterFeatures::kSize>& ClusterFeatures::names() {
  static const std::array<const char*, kSize> n{"height_m",  "long_side_m", "short_side_m", "red_green",
                                                "yellow_blue", "value",     "value_spread"};
  return n;
}

std::array<double, ClusterFeatures::kSize> ClusterFeatures::vector() const {
  const double b = mean_bgr[0] / 255, g = mean_bgr[1] / 255, r = mean_bgr[2] / 255;
  return {height_m, std::max(width_m, depth_m), std::min(width_m, depth_m), r - g, 0.5 * (r + g) - b,
          std::max({r, g, b}), value_spread};
}

void ObjectClassifier::add(const std::string& label, const ClusterFeatures& f) {
  labels_.push_back(label);
  x_.push_back(f.vector());
  fitted_ = false;
}

void ObjectClassifier::fit() {
  if (x_.empty()) throw InvalidInput("tabletop classifier: no labelled examples to learn from");
  const int n = ClusterFeatures::kSize;
  for (int j = 0; j < n; ++j) {
    double m = 0;
    for (const auto& x : x_) m += x[std::size_t(j)];
    m /= double(x_.size());
    double v = 0;
    for (const auto& x : x_) v += (x[std::size_t(j)] - m) * (x[std::size_t(j)] - m);
    v /= double(x_.size());
    mean_[std::size_t(j)] = m;
    // A floor on the spread keeps a constant feature from dominating.
    scale_[std::size_t(j)] = std::max(std::sqrt(v), j < 3 ? 0.01 : 0.05);
  }
  fitted_ = true;
}

ObjectClassifier::Result ObjectClassifier::classify(const ClusterFeatures& f) const {
  if (!fitted_) throw RuntimeFailure("tabletop classifier: classify() before fit() or load()");
  const auto q = f.vector();
  std::vector<std::pair<double, std::size_t>> d;
  d.reserve(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i) {
    double s = 0;
    for (int j = 0; j < ClusterFeatures::kSize; ++j) {
      const double e = (q[std::size_t(j)] - x_[i][std::size_t(j)]) / scale_[std::size_t(j)];
      s += e * e;
    }
    d.emplace_back(std::sqrt(s), i);
  }
  const std::size_t kk = std::min<std::size_t>(std::size_t(std::max(1, k)), d.size());
  std::partial_sort(d.begin(), d.begin() + std::ptrdiff_t(kk), d.end());
  Result r;
  r.distance = d.front().first;
  if (r.distance > max_distance) {
    r.label = "unknown";
    return r;
  }
  // Votes weighted by closeness; ties broken by the nearest.
  std::map<std::string, double> votes;
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < kk; ++i) {
    votes[labels_[d[i].second]] += 1.0 / (1e-6 + d[i].first);
    counts[labels_[d[i].second]]++;
  }
  double best = -1;
  for (const auto& [label, v] : votes)
    if (v > best) best = v, r.label = label;
  r.confidence = double(counts[r.label]) / double(kk);
  return r;
}

std::vector<std::string> ObjectClassifier::classes() const {
  std::set<std::string> s(labels_.begin(), labels_.end());
  return {s.begin(), s.end()};
}

void ObjectClassifier::save(const std::filesystem::path& file) const {
  if (!fitted_) throw RuntimeFailure("tabletop classifier: save() before fit()");
  nlohmann::json j;
  j["format"] = "perspecta.tabletop_classifier";
  j["version"] = 2;
  j["features"] = std::vector<std::string>(ClusterFeatures::names().begin(), ClusterFeatures::names().end());
  j["k"] = k;
  j["max_distance"] = max_distance;
  j["mean"] = mean_;
  j["scale"] = scale_;
  nlohmann::json ex = nlohmann::json::array();
  for (std::size_t i = 0; i < x_.size(); ++i) ex.push_back({{"label", labels_[i]}, {"x", x_[i]}});
  j["examples"] = ex;
  std::ofstream out(file);
  if (!out) throw InvalidInput("tabletop classifier: cannot write " + file.string());
  out << j.dump(1) << '\n';
  if (!out) throw InvalidInput("tabletop classifier: writing " + file.string() + " failed");
}

ObjectClassifier ObjectClassifier::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InvalidInput("tabletop classifier: cannot read " + file.string());
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw InvalidInput("tabletop classifier: " + file.string() + " is not valid JSON: " + e.what());
  }
  const auto bad = [&](const std::string& what) {
    return InvalidInput("tabletop classifier: " + file.string() + ": " + what);
  };
  if (j.value("format", "") != "perspecta.tabletop_classifier") throw bad("not a perspecta.tabletop_classifier model");
  if (const int v = j.value("version", 0); v != 2)
    throw bad("unsupported version " + std::to_string(v) +
              " (expected 2, 7 features; version 1 had 6: re-train it with perspecta-train-objects, models/README.md)");
  ObjectClassifier c;
  try {
    c.k = j.at("k").get<int>();
    c.max_distance = j.at("max_distance").get<double>();
    const auto mean = j.at("mean").get<std::vector<double>>(), scale = j.at("scale").get<std::vector<double>>();
    if (mean.size() != std::size_t(ClusterFeatures::kSize) || scale.size() != mean.size())
      throw bad("expected " + std::to_string(ClusterFeatures::kSize) + " features in mean and scale");
    for (int i = 0; i < ClusterFeatures::kSize; ++i) {
      if (!(scale[std::size_t(i)] > 0)) throw bad("scale must be positive");
      c.mean_[std::size_t(i)] = mean[std::size_t(i)];
      c.scale_[std::size_t(i)] = scale[std::size_t(i)];
    }
    for (const auto& e : j.at("examples")) {
      const auto x = e.at("x").get<std::vector<double>>();
      if (x.size() != std::size_t(ClusterFeatures::kSize)) throw bad("an example has the wrong number of features");
      std::array<double, ClusterFeatures::kSize> a{};
      std::copy(x.begin(), x.end(), a.begin());
      c.labels_.push_back(e.at("label").get<std::string>());
      c.x_.push_back(a);
    }
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("missing or malformed field: ") + e.what());
  }
  if (c.x_.empty()) throw bad("no examples");
  if (c.k < 1) throw bad("k must be at least 1");
  c.fitted_ = true;
  return c;
}

}  // namespace perspecta::objects
