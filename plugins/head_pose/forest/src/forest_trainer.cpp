#include "perspecta/head_pose/forest_trainer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <mutex>
#include <numeric>
#include <random>
#include <string>
#include <thread>

#include <Eigen/Dense>

#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

namespace {

// Portable random helpers over mt19937_64 (std distributions differ between libraries).
struct Random {
  explicit Random(std::uint64_t seed) : gen(seed) {}
  int below(int n) { return n <= 1 ? 0 : int(gen() % std::uint64_t(n)); }
  double uniform() { return double(gen() >> 11) * (1.0 / 9007199254740992.0); }
  std::mt19937_64 gen;
};

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Sufficient statistics of a set of samples: class counts, and first and second moments
// of the head samples' offsets (v) and angles (a).
struct Stats {
  double neg = 0, pos = 0;
  double sv[3] = {0, 0, 0}, svv[6] = {0, 0, 0, 0, 0, 0};
  double sa[3] = {0, 0, 0}, saa[6] = {0, 0, 0, 0, 0, 0};

  void add(const TrainingSample& s) {
    if (!s.head) {
      neg += 1;
      return;
    }
    pos += 1;
    add_moments(s.offset_mm, sv, svv);
    add_moments(s.angles_deg, sa, saa);
  }
  static void add_moments(const Eigen::Vector3f& x, double* s, double* ss) {
    const double a = x[0], b = x[1], c = x[2];
    s[0] += a, s[1] += b, s[2] += c;
    ss[0] += a * a, ss[1] += a * b, ss[2] += a * c, ss[3] += b * b, ss[4] += b * c, ss[5] += c * c;
  }
  void operator+=(const Stats& o) {
    neg += o.neg, pos += o.pos;
    for (int k = 0; k < 3; ++k) sv[k] += o.sv[k], sa[k] += o.sa[k];
    for (int k = 0; k < 6; ++k) svv[k] += o.svv[k], saa[k] += o.saa[k];
  }
  Stats minus(const Stats& o) const {
    Stats r = *this;
    r.neg -= o.neg, r.pos -= o.pos;
    for (int k = 0; k < 3; ++k) r.sv[k] -= o.sv[k], r.sa[k] -= o.sa[k];
    for (int k = 0; k < 6; ++k) r.svv[k] -= o.svv[k], r.saa[k] -= o.saa[k];
    return r;
  }
  double total() const { return neg + pos; }
};

double log_det_cov(const double* s, const double* ss, double n, double reg) {
  Eigen::Matrix3d C;
  const double m0 = s[0] / n, m1 = s[1] / n, m2 = s[2] / n;
  C(0, 0) = ss[0] / n - m0 * m0;
  C(0, 1) = C(1, 0) = ss[1] / n - m0 * m1;
  C(0, 2) = C(2, 0) = ss[2] / n - m0 * m2;
  C(1, 1) = ss[3] / n - m1 * m1;
  C(1, 2) = C(2, 1) = ss[4] / n - m1 * m2;
  C(2, 2) = ss[5] / n - m2 * m2;
  C.diagonal().array() += reg;
  const double det = C.determinant();
  return std::log(std::max(det, reg * reg * reg));
}

double regression_entropy(const Stats& s, double reg) {
  if (s.pos < 2) return 3.0 * std::log(reg);   // 0.5 * 2 * log(reg^3): the smallest possible
  return 0.5 * log_det_cov(s.sv, s.svv, s.pos, reg) + 0.5 * log_det_cov(s.sa, s.saa, s.pos, reg);
}

double class_entropy(const Stats& s) {
  const double n = s.total();
  if (n <= 0) return 0;
  double h = 0;
  for (double c : {s.pos, s.neg})
    if (c > 0) h -= (c / n) * std::log(c / n);
  return h;
}

struct NodeTask {
  std::vector<int> samples;
};

class TreeBuilder {
 public:
  TreeBuilder(const TrainerParams& p, const TrainingSet& set, const std::vector<DepthIntegral>& integrals,
              std::uint64_t seed, std::atomic<std::size_t>* placed)
      : p_(p), set_(set), integrals_(integrals), rng_(seed), placed_(placed) {}

  Tree build(std::vector<int> samples) {
    tree_.max_depth = p_.max_depth;
    tree_.nodes.emplace_back();
    grow(0, std::move(samples), 0);
    return std::move(tree_);
  }

 private:
  float feature(const TrainingSample& s, const SplitTest& t) const {
    return integrals_[std::size_t(s.image)].feature(s.x, s.y, t);
  }

  SplitTest random_test() {
    const int pw = set_.patch_width, ph = set_.patch_height;
    const int mr = std::max(1, std::min({p_.max_rect_size, pw, ph}));
    SplitTest t;
    t.w1 = std::int16_t(1 + rng_.below(mr));
    t.h1 = std::int16_t(1 + rng_.below(mr));
    t.w2 = std::int16_t(1 + rng_.below(mr));
    t.h2 = std::int16_t(1 + rng_.below(mr));
    t.x1 = std::int16_t(rng_.below(pw - t.w1 + 1));
    t.y1 = std::int16_t(rng_.below(ph - t.h1 + 1));
    t.x2 = std::int16_t(rng_.below(pw - t.w2 + 1));
    t.y2 = std::int16_t(rng_.below(ph - t.h2 + 1));
    return t;
  }

  void make_leaf(int node, const std::vector<int>& samples) {
    Leaf leaf;
    Eigen::Vector3d sv = Eigen::Vector3d::Zero(), sa = Eigen::Vector3d::Zero();
    int pos = 0;
    for (int i : samples) {
      const TrainingSample& s = set_.samples[std::size_t(i)];
      if (!s.head) continue;
      ++pos;
      sv += s.offset_mm.cast<double>();
      sa += s.angles_deg.cast<double>();
    }
    leaf.p_head = samples.empty() ? 0.f : float(double(pos) / double(samples.size()));
    if (pos > 0) {
      const Eigen::Vector3d mv = sv / pos;
      leaf.offset_mm = mv.cast<float>();
      leaf.angles_deg = (sa / pos).cast<float>();
      double var = 0;
      for (int i : samples) {
        const TrainingSample& s = set_.samples[std::size_t(i)];
        if (s.head) var += (s.offset_mm.cast<double>() - mv).squaredNorm();
      }
      leaf.trace = float(var / pos);
      // Spread of the angles: leaves whose patches disagree on the pose vote less (estimator).
      const Eigen::Vector3d ma = sa / pos;
      Eigen::Vector3d va = Eigen::Vector3d::Zero();
      for (int i : samples) {
        const TrainingSample& s = set_.samples[std::size_t(i)];
        if (s.head) va += (s.angles_deg.cast<double>() - ma).cwiseAbs2();
      }
      leaf.angle_sd_deg = (va / pos).cwiseSqrt().cast<float>();
    } else {
      leaf.trace = 1e9f;
    }
    tree_.nodes[std::size_t(node)].left = -1;
    tree_.nodes[std::size_t(node)].leaf = std::int32_t(tree_.leaves.size());
    tree_.leaves.push_back(leaf);
    if (placed_) placed_->fetch_add(samples.size(), std::memory_order_relaxed);
  }

  void grow(int node, std::vector<int> samples, int depth) {
    Stats all;
    for (int i : samples) all.add(set_.samples[std::size_t(i)]);
    if (depth >= p_.max_depth || int(samples.size()) < 2 * p_.min_samples || all.pos == 0) {
      make_leaf(node, samples);
      return;
    }
    const double reg = p_.regulariser;
    const double h_class = class_entropy(all);
    const double h_reg = regression_entropy(all, reg);
    const double w_reg = 1.0 - std::exp(-double(depth) / p_.lambda);
    const int T = std::max(1, p_.thresholds_per_test);

    double best_gain = -1e300;
    SplitTest best;
    bool found = false;
    std::vector<float> f(samples.size());
    std::vector<float> thr(static_cast<std::size_t>(T));
    std::vector<Stats> bins(static_cast<std::size_t>(T) + 1);
    for (int k = 0; k < p_.tests_per_node; ++k) {
      SplitTest t = random_test();
      float lo = 1e30f, hi = -1e30f;
      for (std::size_t j = 0; j < samples.size(); ++j) {
        f[j] = feature(set_.samples[std::size_t(samples[j])], t);
        lo = std::min(lo, f[j]);
        hi = std::max(hi, f[j]);
      }
      if (!(hi - lo > 1e-3f)) continue;
      for (int q = 0; q < T; ++q) thr[std::size_t(q)] = float(lo + (hi - lo) * rng_.uniform());
      std::sort(thr.begin(), thr.end());
      for (Stats& b : bins) b = Stats{};
      for (std::size_t j = 0; j < samples.size(); ++j) {
        const std::size_t b = std::size_t(std::upper_bound(thr.begin(), thr.end(), f[j]) - thr.begin());
        bins[b].add(set_.samples[std::size_t(samples[j])]);
      }
      // Split at thr[q]: left = values < thr[q] = bins 0..q, right = the rest.
      Stats left;
      for (int q = 0; q < T; ++q) {
        left += bins[std::size_t(q)];
        const Stats right = all.minus(left);
        if (left.total() < p_.min_samples || right.total() < p_.min_samples) continue;
        const double n = all.total();
        const double ig_c = h_class - (left.total() / n) * class_entropy(left) - (right.total() / n) * class_entropy(right);
        double ig_r = 0;
        if (all.pos >= 2 && w_reg > 0)
          ig_r = h_reg - (left.pos / all.pos) * regression_entropy(left, reg) -
                 (right.pos / all.pos) * regression_entropy(right, reg);
        const double gain = ig_c + w_reg * ig_r;
        if (gain > best_gain) {
          best_gain = gain;
          best = t;
          best.threshold = thr[std::size_t(q)];
          found = true;
        }
      }
    }
    if (!found) {
      make_leaf(node, samples);
      return;
    }
    std::vector<int> left_set, right_set;
    for (int i : samples)
      (feature(set_.samples[std::size_t(i)], best) >= best.threshold ? right_set : left_set).push_back(i);
    if (left_set.empty() || right_set.empty()) {
      make_leaf(node, samples);
      return;
    }
    samples.clear();
    samples.shrink_to_fit();
    const int left = int(tree_.nodes.size());
    tree_.nodes.emplace_back();
    tree_.nodes.emplace_back();
    tree_.nodes[std::size_t(node)].test = best;
    tree_.nodes[std::size_t(node)].left = left;
    grow(left, std::move(left_set), depth + 1);
    grow(left + 1, std::move(right_set), depth + 1);
  }

  const TrainerParams& p_;
  const TrainingSet& set_;
  const std::vector<DepthIntegral>& integrals_;
  Random rng_;
  std::atomic<std::size_t>* placed_;
  Tree tree_;
};

}  // namespace

void validate_training_set(const TrainingSet& set) {
  if (set.patch_width < 4 || set.patch_height < 4)
    throw InvalidInput("training set: patch size must be at least 4x4");
  if (set.samples.empty()) throw InvalidInput("training set has no samples");
  for (std::size_t i = 0; i < set.images.size(); ++i) {
    const TrainingImage& im = set.images[i];
    if (im.depth_mm.size() != std::size_t(im.width) * std::size_t(im.height))
      throw InvalidInput("training image " + std::to_string(i) + ": depth size does not match " +
                         std::to_string(im.width) + "x" + std::to_string(im.height));
  }
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const TrainingSample& s = set.samples[i];
    if (s.image < 0 || std::size_t(s.image) >= set.images.size())
      throw InvalidInput("training sample " + std::to_string(i) + ": image index " + std::to_string(s.image) +
                         " out of range");
    const TrainingImage& im = set.images[std::size_t(s.image)];
    if (s.x < 0 || s.y < 0 || s.x + set.patch_width > im.width || s.y + set.patch_height > im.height)
      throw InvalidInput("training sample " + std::to_string(i) + ": patch outside its image");
    if (!s.offset_mm.allFinite() || !s.angles_deg.allFinite())
      throw InvalidInput("training sample " + std::to_string(i) + ": non-finite label");
  }
}

ForestTrainer::ForestTrainer(TrainerParams params) : params_(params) {
  if (params_.trees < 1) throw InvalidInput("trainer: trees must be >= 1");
  if (params_.max_depth < 1 || params_.max_depth > 30) throw InvalidInput("trainer: max_depth must be in [1, 30]");
  if (params_.min_samples < 1) throw InvalidInput("trainer: min_samples must be >= 1");
  if (params_.tests_per_node < 1) throw InvalidInput("trainer: tests_per_node must be >= 1");
  if (!(params_.sample_fraction > 0 && params_.sample_fraction <= 1))
    throw InvalidInput("trainer: sample_fraction must be in (0, 1]");
  if (!(params_.lambda > 0)) throw InvalidInput("trainer: lambda must be positive");
  if (!(params_.regulariser > 0)) throw InvalidInput("trainer: regulariser must be positive");
}

Tree ForestTrainer::train_tree(const TrainingSet& set, const std::vector<DepthIntegral>& integrals, int tree_index,
                               std::atomic<std::size_t>* placed) const {
  const std::uint64_t seed = mix(params_.seed ^ mix(std::uint64_t(tree_index) + 0x51ED270B27ULL));
  Random pick(mix(seed + 1));
  std::vector<int> all(set.samples.size());
  std::iota(all.begin(), all.end(), 0);
  const std::size_t n = std::max<std::size_t>(1, std::size_t(std::llround(params_.sample_fraction * double(all.size()))));
  if (n < all.size()) {
    for (std::size_t i = 0; i < n; ++i) std::swap(all[i], all[i + std::size_t(pick.below(int(all.size() - i)))]);
    all.resize(n);
    std::sort(all.begin(), all.end());
  }
  TreeBuilder builder(params_, set, integrals, seed, placed);
  return builder.build(std::move(all));
}

Forest ForestTrainer::train(const TrainingSet& set, const std::function<void(const TrainingProgress&)>& progress) const {
  validate_training_set(set);
  std::vector<DepthIntegral> integrals(set.images.size());
  for (std::size_t i = 0; i < set.images.size(); ++i)
    integrals[i].compute(set.images[i].depth_mm.data(), set.images[i].width, set.images[i].height);

  Forest forest;
  forest.has_angle_spread = true;
  forest.patch_width = set.patch_width;
  forest.patch_height = set.patch_height;
  forest.trees.resize(std::size_t(params_.trees));

  const int threads = params_.threads > 0 ? params_.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<int> next{0}, done{0};
  std::atomic<std::size_t> placed{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto worker = [&] {
    for (int t; (t = next.fetch_add(1)) < params_.trees;) {
      try {
        forest.trees[std::size_t(t)] = train_tree(set, integrals, t, &placed);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::min(threads, params_.trees); ++i) pool.emplace_back(worker);
  const std::size_t per_tree =
      std::max<std::size_t>(1, std::size_t(std::llround(params_.sample_fraction * double(set.samples.size()))));
  TrainingProgress p;
  p.trees_total = params_.trees;
  p.samples_total = per_tree * std::size_t(params_.trees);
  auto last = std::chrono::steady_clock::now();
  while (done.load() < params_.trees) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (progress && std::chrono::steady_clock::now() - last > std::chrono::milliseconds(500)) {
      last = std::chrono::steady_clock::now();
      p.trees_done = done.load();
      p.samples_placed = placed.load();
      progress(p);
    }
  }
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  if (progress) {
    p.trees_done = params_.trees;
    p.samples_placed = placed.load();
    progress(p);
  }
  return forest;
}

}  // namespace perspecta::head_pose
