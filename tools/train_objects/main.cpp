// perspecta-train-objects: learns objects.tabletop's classifier from rendered random tables
// (training_tables.hpp) and measures it on other, unseen tables (models/README.md).
//
//   perspecta-train-objects --out models/objects.json          # the committed model
//   perspecta-train-objects --evaluate models/objects.json     # figures on the test tables only
//   perspecta-train-objects --diagnose models/objects.json     # why objects are missed (generated scenes)
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/objects/tabletop.hpp"
#include "perspecta/synthetic/scene_generator.hpp"
#include "diagnose.hpp"
#include "training_tables.hpp"

using namespace perspecta;
using namespace perspecta::objects;

namespace {

std::vector<Eigen::Vector3d> true_heads_R(const SceneTruth& t) {
  std::vector<Eigen::Vector3d> h;
  for (const auto& p : t.heads.heads) h.push_back(t.T_R_K * p.centre_K);
  return h;
}

// The label a cluster learns: the true object within match_m, or an occluder (horizontally
// within its reach); empty: neither (not learnt).
std::string label_of(const TabletopCluster& c, const LabelledFrame& f, double match_m) {
  const Object* best = nullptr;
  double bd = match_m;
  for (const Object& o : f.truth->objects.objects) {
    const double d = (o.position_R - c.centre_R).norm();
    if (d < bd) bd = d, best = &o;
  }
  if (best) return best->label;
  for (const Object& o : f.occluders)
    if ((o.position_R - c.centre_R).head<2>().norm() < 0.12) return kOccluderLabel;
  return {};
}

struct Counts {
  int truths = 0, found = 0, right = 0;
};

// Table `t` of a set: the first `own` are random_table_scene (the paper's and the demo's
// object appearances), the rest the scene generator's people_around_table scenes.
std::string table_scene(int t, int own, std::uint64_t seed, int frames) {
  if (t < own) return random_table_scene(seed, frames);
  synthetic::SceneGeneratorOptions o;
  o.frames = frames;
  return synthetic::generate_table_scene(seed, o);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Learns objects.tabletop's classifier from rendered random tables (models/objects.json)"};
  std::string out, evaluate, diagnose;
  DiagnoseOptions diag;
  DetectorOptions detector;   // objects.tabletop's defaults
  int train_tables = 60, test_tables = 20, generated_train = 60, generated_test = 20, frames = 2, k = 3;
  std::uint64_t train_seed = 1001, test_seed = 100001;
  double match_m = 0.08, max_distance = 3.0;
  app.add_option("--out", out, "write the model here (JSON)");
  app.add_option("--evaluate", evaluate, "only measure this model on the test tables");
  app.add_option("--train-tables", train_tables, "random tables learnt from")->check(CLI::Range(1, 100000));
  app.add_option("--test-tables", test_tables, "other random tables measured on")->check(CLI::Range(0, 100000));
  app.add_option("--generated-train", generated_train, "scene-generator scenes learnt from (after the tables)")
      ->check(CLI::Range(0, 100000));
  app.add_option("--generated-test", generated_test, "scene-generator scenes measured on")->check(CLI::Range(0, 100000));
  app.add_option("--frames", frames, "frames per table (depth noise differs)")->check(CLI::Range(1, 1000));
  app.add_option("--train-seed", train_seed, "seed of the first training table (one seed per table)");
  app.add_option("--test-seed", test_seed, "seed of the first test table");
  app.add_option("--k", k, "neighbours that vote")->check(CLI::Range(1, 50));
  app.add_option("--max-distance", max_distance, "farther than this (standardised) from every example: unknown");
  app.add_option("--match-m", match_m, "a cluster learns the label of the true object within this distance (m)");
  app.add_option("--diagnose", diagnose, "classify this model's misses on generated scenes (people_around_table)");
  app.add_option("--diagnose-seed", diag.first_seed, "--diagnose: seed of the first generated scene");
  app.add_option("--diagnose-scenes", diag.scenes, "--diagnose: generated scenes")->check(CLI::Range(1, 100000));
  app.add_option("--diagnose-frames", diag.frames, "--diagnose: frames per scene")->check(CLI::Range(1, 1000));
  app.add_option("--cluster-tolerance", detector.segment.cluster_tolerance_m,
                 "objects.tabletop's cluster_tolerance_m (training, measuring and --diagnose)");
  app.add_option("--cluster-point-gap", detector.segment.cluster_point_gap,
                 "objects.tabletop's cluster_point_gap (true / false)");
  app.add_option("--outline-margin", detector.segment.outline_margin_m, "objects.tabletop's outline_margin_m");
  CLI11_PARSE(app, argc, argv);
  if (int(!out.empty()) + int(!evaluate.empty()) + int(!diagnose.empty()) != 1) {
    std::fprintf(stderr,
                 "perspecta-train-objects: give one of --out (train), --evaluate (measure a model) or --diagnose "
                 "(classify a model's misses)\n");
    return 2;
  }
  try {
    if (!diagnose.empty()) {
      diag.match_m = 0.08;
      const MissDiagnosis m =
          diagnose_misses(std::make_shared<const ObjectClassifier>(ObjectClassifier::load(diagnose)), detector, diag);
      std::printf("generated scenes %llu-%llu x %d frames: %d true objects, %d found (%.1f%%), %d labelled right; "
                  "%d object-frames never seen by the camera so far; %d id changes; %d reported from memory (%d of them "
                  "paired with a true object)\n\n| why missed | count |\n|---|---|\n",
                  (unsigned long long)diag.first_seed, (unsigned long long)(diag.first_seed + diag.scenes - 1),
                  diag.frames, m.true_objects, m.found, 100.0 * m.found / std::max(1, m.true_objects), m.right_labels,
                  m.never_observed, m.id_changes, m.remembered, m.found_remembered);
      for (const auto& [why, n] : m.misses) std::printf("| %s | %d |\n", why.c_str(), n);
      std::printf("\n| spurious object | count |\n|---|---|\n");
      for (const auto& [what, n] : m.spurious) std::printf("| %s | %d |\n", what.c_str(), n);
      return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const TabletopOptions& opt = detector.segment;
    ObjectClassifier model;
    if (!out.empty()) {
      model.k = k;
      model.max_distance = max_distance;
      int examples = 0;
      for (int t = 0; t < train_tables + generated_train; ++t) {
        const std::uint64_t seed = train_seed + std::uint64_t(t);
        for (const LabelledFrame& f :
             render_table_scene(table_scene(t, train_tables, seed, frames), "train", frames, seed)) {
          const auto r = segment_tabletop(f.cloud->points, f.cloud->colors, f.cloud->T_R_K, opt, true_heads_R(*f.truth));
          for (const auto& c : r.clusters)
            if (const std::string l = label_of(c, f, match_m); !l.empty()) model.add(l, c.features), ++examples;
        }
      }
      model.fit();
      std::filesystem::create_directories(std::filesystem::absolute(out).parent_path());
      model.save(out);
      std::fprintf(stderr, "learnt %d clusters of %zu classes from %d + %d generated tables x %d frames into %s (%.0f s)\n",
                   examples, model.classes().size(), train_tables, generated_train, frames, out.c_str(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    } else {
      model = ObjectClassifier::load(evaluate);
    }
    // Unseen tables: every true object found (within 6 cm), its label; spurious detections.
    std::map<std::string, Counts> per;
    int spurious = 0, occluders = 0, occluders_dropped = 0;
    for (int t = 0; t < test_tables + generated_test; ++t) {
      const std::uint64_t seed = test_seed + std::uint64_t(t);
      for (const LabelledFrame& f : render_table_scene(table_scene(t, test_tables, seed, frames), "test", frames, seed)) {
        const auto r = segment_tabletop(f.cloud->points, f.cloud->colors, f.cloud->T_R_K, opt, true_heads_R(*f.truth));
        std::vector<std::string> labels;
        std::vector<bool> used(r.clusters.size(), false);
        for (const auto& c : r.clusters) labels.push_back(model.classify(c.features).label);
        for (const Object& o : f.truth->objects.objects) {
          Counts& n = per[o.label];
          ++n.truths;
          int best = -1;
          double bd = 0.06;
          for (std::size_t i = 0; i < r.clusters.size(); ++i) {
            const double d = (r.clusters[i].centre_R - o.position_R).norm();
            if (!used[i] && d < bd) bd = d, best = int(i);
          }
          if (best < 0) continue;
          used[std::size_t(best)] = true;
          ++n.found;
          n.right += labels[std::size_t(best)] == o.label;
        }
        for (std::size_t i = 0; i < r.clusters.size(); ++i) {
          if (used[i]) continue;
          const bool occ = label_of(r.clusters[i], f, 0.0) == kOccluderLabel;
          const bool dropped = labels[i] == kOccluderLabel || labels[i] == "unknown";
          occluders += occ, occluders_dropped += occ && dropped;
          spurious += !occ && !dropped;
        }
      }
    }
    if (test_tables + generated_test > 0) {
      std::printf("| class | true | found | labelled right |\n|---|---|---|---|\n");
      Counts all;
      for (const auto& [label, n] : per) {
        std::printf("| %s | %d | %d | %d |\n", label.c_str(), n.truths, n.found, n.right);
        all.truths += n.truths, all.found += n.found, all.right += n.right;
      }
      std::printf("| **all** | %d | %d (%.1f%%) | %d (%.1f%% of found) |\n", all.truths, all.found,
                  100.0 * all.found / std::max(1, all.truths), all.right, 100.0 * all.right / std::max(1, all.found));
      std::printf("\n%d + %d generated test tables x %d frames (seeds %llu-%llu): occluder clusters %d, dropped %d; "
                  "other spurious detections %d\n",
                  test_tables, generated_test, frames, (unsigned long long)test_seed,
                  (unsigned long long)(test_seed + test_tables + generated_test - 1), occluders, occluders_dropped,
                  spurious);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "perspecta-train-objects: %s\n", e.what());
    return 2;
  }
  return 0;
}
