#include "perspecta/learning/trajectory_learner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <tbb/parallel_for.h>

#include "perspecta/errors.hpp"
#include "perspecta/learning/phase_alignment.hpp"

namespace perspecta::learning {

namespace {

// Time at a fractional sample index of t (linear interpolation).
double time_at(const Eigen::VectorXd& t, double index) {
  const double i = std::clamp(index, 0.0, double(t.size() - 1));
  const Eigen::Index lo = Eigen::Index(std::floor(i));
  const Eigen::Index hi = std::min<Eigen::Index>(lo + 1, t.size() - 1);
  const double f = i - double(lo);
  return (1 - f) * t(lo) + f * t(hi);
}

}  // namespace

DiscreteHmm initial_left_right_model(const std::vector<SymbolSequence>& seqs, const std::vector<double>& boundaries,
                                     int symbols, int max_jump, double pseudocount) {
  if (boundaries.size() < 2 || seqs.empty())
    throw InvalidInput("initial_left_right_model: need sequences and at least two boundaries");
  const int N = int(boundaries.size()) - 1;
  DiscreteHmm m = DiscreteHmm::bakis(N, symbols, max_jump);
  m.set_end_in_last_state(true);
  Eigen::MatrixXd counts = Eigen::MatrixXd::Constant(N, symbols, std::max(pseudocount, 1e-3));
  Eigen::VectorXd duration = Eigen::VectorXd::Zero(N);
  for (const auto& o : seqs) {
    const int T = int(o.size());
    for (int j = 0; j < N; ++j) {
      const int a = int(std::lround(boundaries[std::size_t(j)] * (T - 1)));
      const int b = j + 1 == N ? T : int(std::lround(boundaries[std::size_t(j) + 1] * (T - 1)));
      for (int t = a; t < b; ++t) counts(j, o[std::size_t(t)]) += 1;
      duration(j) += std::max(1, b - a);
    }
  }
  duration /= double(seqs.size());
  for (int j = 0; j < N; ++j) m.emission().row(j) = counts.row(j) / counts.row(j).sum();
  for (int i = 0; i < N; ++i) {
    m.transition().row(i).setZero();
    const int last = std::min(N - 1, i + max_jump);
    if (last == i) {
      m.transition()(i, i) = 1.0;
      continue;
    }
    const double leave = std::min(0.5, 1.0 / std::max(1.0, duration(i)));
    const double skip = last > i + 1 ? 0.05 : 0.0;   // a little mass on the longer jumps
    m.transition()(i, i) = 1.0 - leave;
    m.transition()(i, i + 1) = leave * (1.0 - skip);
    for (int j = i + 2; j <= last; ++j) m.transition()(i, j) = leave * skip / double(last - i - 1);
  }
  return m;
}

LearningResult learn_generalised_trajectory(std::vector<Demonstration> demos, const LearnerOptions& opt) {
  prepare_demonstrations(demos, opt.angle_columns, "learner");
  if (opt.max_jump < 1) throw InvalidInput("learner: max_jump must be >= 1, got " + std::to_string(opt.max_jump));
  if (opt.min_states < 2 || opt.max_states < opt.min_states)
    throw InvalidInput("learner: need 2 <= min_states <= max_states");
  const int K = int(demos.size());
  const int D = int(demos[0].x.cols());
  LearningResult res;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto now = std::chrono::steady_clock::now();
    res.stage_ms.emplace_back(stage, std::chrono::duration<double, std::milli>(now - clock).count());
    clock = now;
  };

  // Observations and vector quantisation (paper B §VI: codebook of 128 with LBG).
  res.model.encoder = ObservationEncoder::fit(demos, opt.observations);
  std::vector<Eigen::MatrixXd> feats;
  Eigen::Index total = 0;
  for (const auto& d : demos) {
    feats.push_back(res.model.encoder.encode(d));
    total += d.x.rows();
  }
  Eigen::MatrixXd all(total, 2 * D);
  for (Eigen::Index r = 0, k = 0; k < K; ++k) {
    all.middleRows(r, feats[std::size_t(k)].rows()) = feats[std::size_t(k)];
    r += feats[std::size_t(k)].rows();
  }
  lap("observations");
  LbgOptions lbg = opt.lbg;
  lbg.codebook_size = int(std::min<Eigen::Index>(lbg.codebook_size, total));
  res.model.codebook = train_lbg(all, lbg, &res.lbg);
  std::vector<SymbolSequence> seqs;
  double best_distortion = std::numeric_limits<double>::infinity();
  int shortest = std::numeric_limits<int>::max();
  for (int k = 0; k < K; ++k) {
    seqs.push_back(res.model.codebook.quantise(feats[std::size_t(k)]));
    const double dist = res.model.codebook.distortion(feats[std::size_t(k)]);
    if (dist < best_distortion) {
      best_distortion = dist;
      res.minimum_distortion = k;
    }
    shortest = std::min(shortest, int(demos[std::size_t(k)].x.rows()));
  }

  lap("lbg");

  // Number of states: regions between the key points of the minimum-distortion demonstration.
  const Eigen::MatrixXd& fmin = feats[std::size_t(res.minimum_distortion)];
  res.initial_keypoints = significant_change_keypoints(fmin, D, opt.keypoints);
  const int feasible = std::max(2, shortest - 1);   // at least ~one sample per state for every demonstration
  std::vector<double> boundaries;
  int N;
  if (opt.states > 0) {
    N = opt.states;
    if (N > feasible)
      throw InvalidInput("learner: states = " + std::to_string(N) + " but the shortest demonstration has only " +
                         std::to_string(shortest) + " samples");
  } else {
    N = std::clamp(int(res.initial_keypoints.size()) - 1, opt.min_states, std::min(opt.max_states, feasible));
  }
  if (N == int(res.initial_keypoints.size()) - 1) {
    const double Tm = double(fmin.rows() - 1);
    for (int k : res.initial_keypoints) boundaries.push_back(double(k) / Tm);
  } else {
    for (int j = 0; j <= N; ++j) boundaries.push_back(double(j) / N);
  }

  // Discrete Bakis HMM trained with Baum-Welch over all demonstrations.
  res.model.hmm = initial_left_right_model(seqs, boundaries, res.model.codebook.size(), opt.max_jump,
                                opt.baum_welch.emission_pseudocount);
  lap("states");
  res.baum_welch = res.model.hmm.baum_welch(seqs, opt.baum_welch);
  lap("baum_welch");

  // Viterbi paths, the reference demonstration, key points at state transitions.
  double best_ll = -std::numeric_limits<double>::infinity();
  std::vector<std::vector<StateKeypoint>> keys(static_cast<std::size_t>(K));
  for (int k = 0; k < K; ++k) {
    const ViterbiPath p = res.model.hmm.viterbi(seqs[std::size_t(k)]);
    res.state_paths.push_back(p.states);
    const double ll = res.model.hmm.log_likelihood(seqs[std::size_t(k)]);
    res.log_likelihood.push_back(ll);
    const double per_sample = ll / double(seqs[std::size_t(k)].size());
    if (per_sample > best_ll) {
      best_ll = per_sample;
      res.reference = k;
    }
    keys[std::size_t(k)] = transition_keypoints(p.states, N);
  }

  lap("viterbi");

  // Multi-dimensional DTW of every demonstration onto the reference: key-point times on
  // the reference's time vector.
  const Demonstration& ref = demos[std::size_t(res.reference)];
  const Eigen::MatrixXd ref_pose = res.model.encoder.encode_pose(ref);
  DtwOptions dopt;
  dopt.band = band_samples(opt.dtw_band, ref.x.rows());
  // The alignments are independent: computed in parallel, used in order (deterministic).
  std::vector<std::vector<double>> mapped(static_cast<std::size_t>(K));
  tbb::parallel_for(0, K, [&](int k) {
    const Demonstration& d = demos[std::size_t(k)];
    auto& m = mapped[std::size_t(k)];
    if (k == res.reference) {
      m.resize(std::size_t(d.x.rows()));
      for (std::size_t i = 0; i < m.size(); ++i) m[i] = double(i);
    } else {
      m = map_through_path(dtw(res.model.encoder.encode_pose(d), ref_pose, dopt), int(d.x.rows()));
    }
  });
  for (int k = 0; k < K; ++k) {
    const Demonstration& d = demos[std::size_t(k)];
    for (const StateKeypoint& s : keys[std::size_t(k)]) {
      AlignedKeypoint a;
      a.demonstration = k;
      a.index = s.index;
      a.state = s.state;
      a.time = time_at(ref.t, mapped[std::size_t(k)][std::size_t(s.index)]);
      a.value = d.x.row(s.index);
      res.keypoints.push_back(std::move(a));
    }
  }

  lap("dtw");

  // Weights: the spread of the key points that enter the same state (standardised pose).
  if (opt.weighting == KeypointWeighting::inverse_variance) {
    std::vector<double> var(std::size_t(N) + 1, -1.0);
    const Eigen::RowVectorXd scale = res.model.encoder.scale().head(D);
    for (int s = 0; s <= N; ++s) {
      Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(D);
      int n = 0;
      for (const auto& a : res.keypoints)
        if (a.state == s) {
          mean += a.value.cwiseQuotient(scale);
          ++n;
        }
      if (n < 2) continue;
      mean /= n;
      double v = 0;
      for (const auto& a : res.keypoints)
        if (a.state == s) v += (a.value.cwiseQuotient(scale) - mean).squaredNorm();
      var[std::size_t(s)] = v / n;
    }
    std::vector<double> known;
    for (double v : var)
      if (v >= 0) known.push_back(v);
    double fallback = 1.0;
    if (!known.empty()) {
      std::nth_element(known.begin(), known.begin() + long(known.size() / 2), known.end());
      fallback = known[known.size() / 2];
    }
    for (auto& a : res.keypoints) {
      const double v = var[std::size_t(a.state)] >= 0 ? var[std::size_t(a.state)] : fallback;
      a.weight = 1.0 / (v + 1e-4);
    }
  }

  // Smoothing cubic spline through all key points, sampled on the common time vector.
  const Eigen::Index nk = Eigen::Index(res.keypoints.size());
  Eigen::VectorXd x(nk), w(nk);
  Eigen::MatrixXd y(nk, D);
  for (Eigen::Index i = 0; i < nk; ++i) {
    x(i) = res.keypoints[std::size_t(i)].time;
    y.row(i) = res.keypoints[std::size_t(i)].value;
    w(i) = res.keypoints[std::size_t(i)].weight;
  }
  SmoothingSplineOptions so = opt.spline;
  if (so.p < 0 && opt.limit_spline_dof && so.max_dof <= 0) so.max_dof = double(N + 1);
  res.spline = SmoothingSpline::fit(x, y, w, so);
  res.generalised.name = "generalised";
  res.generalised.t = opt.output_samples > 1
                          ? Eigen::VectorXd::LinSpaced(opt.output_samples, ref.t(0), ref.t(ref.t.size() - 1))
                          : ref.t;
  res.generalised.x = res.spline.evaluate(res.generalised.t);
  lap("spline");
  return res;
}

Demonstration dtw_mean_trajectory(std::vector<Demonstration> demos, double dtw_band) {
  prepare_demonstrations(demos, {}, "dtw_mean");
  const int K = int(demos.size());
  const ObservationEncoder enc = ObservationEncoder::fit(demos, {});
  std::vector<Eigen::MatrixXd> pose;
  for (const auto& d : demos) pose.push_back(enc.encode_pose(d));
  const int centre = medoid(dtw_distance_matrix(demos, dtw_band));
  const Demonstration& ref = demos[std::size_t(centre)];
  const Eigen::Index T = ref.x.rows(), D = ref.x.cols();
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(T, D);
  DtwOptions o;
  o.band = band_samples(dtw_band, T);
  for (int k = 0; k < K; ++k) {
    if (k == centre) {
      sum += ref.x;
      continue;
    }
    const DtwResult r = dtw(pose[std::size_t(k)], pose[std::size_t(centre)], o);
    Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(T, D);
    Eigen::VectorXd n = Eigen::VectorXd::Zero(T);
    for (const auto& [i, j] : r.path) {
      acc.row(j) += demos[std::size_t(k)].x.row(i);
      n(j) += 1;
    }
    sum += (acc.array().colwise() / n.array()).matrix();
  }
  Demonstration out;
  out.name = "dtw_mean";
  out.t = ref.t;
  out.x = sum / double(K);
  return out;
}

}  // namespace perspecta::learning
