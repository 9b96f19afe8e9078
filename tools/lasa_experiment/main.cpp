// LASA handwriting experiment (issue 15, item 4): for every shape, learn from 5
// demonstrations and hold out 2; compare the paper's pipeline (learner.hmm_keypoints), the
// DTW-mean baseline and the new learners (GMR, ProMP, the multi-modal front end, ProMP
// reproduced from the held-out start) by the RMSE along the DTW path to the held-out
// demonstrations. Writes the table into docs/learning.md (between the lasa-table markers)
// and the plots to docs/images/learning_<shape>.png. With --from-ab DIR it only tabulates a
// `perspecta ab configs/experiments/lasa_learning.yaml --out DIR` run (through core/ab; the
// table of docs/learning.md is that one), without plots.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "lasa_evaluation.hpp"
#include "perspecta/data.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/sinks/trajectory_plot.hpp"

namespace fs = std::filesystem;
using namespace perspecta;

namespace {

std::string fmt(double v, int decimals = 2) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::vector<Trajectory> to_messages(const std::vector<learning::Demonstration>& d) {
  std::vector<Trajectory> out;
  for (const auto& x : d) out.push_back(learning::to_trajectory(x, {"x", "y"}));
  return out;
}

void replace_block(const fs::path& md, const std::string& table) {
  const std::string begin = "<!-- lasa-table:begin -->", end = "<!-- lasa-table:end -->";
  std::string text;
  if (fs::exists(md)) {
    std::ifstream in(md);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const auto b = text.find(begin), e = text.find(end);
  const std::string block = begin + "\n" + table + end;
  if (b != std::string::npos && e != std::string::npos && e > b)
    text = text.substr(0, b) + block + text.substr(e + end.size());
  else
    text += "\n" + block + "\n";
  std::ofstream out(md);
  out << text;
  out.close();
  if (!out) throw InvalidInput("cannot write " + md.string() + " (is the --docs folder there and writable?)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"LASA handwriting: generalised trajectories from 5 demonstrations, tested on 2 held out"};
  std::string data = data_path("lasa-handwriting").string();
  std::string docs = std::string(PERSPECTA_SOURCE_DIR) + "/docs";
  std::vector<int> train{0, 1, 2, 3, 4};
  bool plots = true, write_docs = true;
  app.add_option("--data", data, "folder of LASA .mat files");
  app.add_option("--docs", docs, "docs folder (learning.md, images/)");
  app.add_option("--train", train, "indices of the training demonstrations");
  app.add_flag("!--no-plots", plots, "skip the PNG plots");
  app.add_flag("!--no-docs", write_docs, "print the table only");
  std::string from_ab;
  app.add_option("--from-ab", from_ab,
                 "tabulate a `perspecta ab configs/experiments/lasa_learning.yaml --out DIR` folder instead of "
                 "learning here (the table only, no plots)");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!from_ab.empty()) {
      const std::string table = lasa::lasa_table(lasa::shapes_from_ab(from_ab));
      std::cout << table;
      if (write_docs) {
        const fs::path md = fs::path(docs) / "learning.md";
        replace_block(md, table);
        std::cout << "wrote " << md.string() << "\n";
      }
      return 0;
    }
    std::vector<fs::path> files;
    if (!fs::is_directory(data)) throw InvalidInput(data + ": no such folder (set PERSPECTA_DATA or --data)");
    for (const auto& e : fs::directory_iterator(data))
      if (e.path().extension() == ".mat") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InvalidInput(data + ": no .mat files");
    const auto& names = lasa::variant_names();
    const std::size_t V = names.size(), baseline = 1;
    const std::size_t shown = std::size_t(std::find(names.begin(), names.end(), "promp_from_start") - names.begin());

    std::vector<lasa::ShapeResult> rows;
    std::vector<ColorImage> tiles;
    for (const auto& f : files) {
      rows.push_back(lasa::evaluate_shape(f, train));
      const auto& r = rows.back();
      std::printf("%-16s modes %d", r.shape.c_str(), r.modes);
      for (std::size_t v = 0; v < V; ++v) std::printf("  %s %.2f", names[v].c_str(), 1000 * r.rmse[v]);
      std::printf(" mm\n");
      if (plots) {
        sinks::TrajectoryPlotData d;
        d.demonstrations = to_messages(r.train);
        d.references = to_messages(r.held_out);
        d.others.emplace_back("mean of DTW-aligned", learning::to_trajectory(r.results[baseline], {"x", "y"}));
        d.others.emplace_back("HMM key points", learning::to_trajectory(r.results[0], {"x", "y"}));
        d.result = learning::to_trajectory(r.results[shown], {"x", "y"});
        sinks::TrajectoryPlotOptions po;
        po.title = "LASA " + r.shape + ": RMSE to held out, multi-modal ProMP from start " + fmt(1000 * r.rmse[shown]) +
                   " mm, DTW mean " + fmt(1000 * r.rmse[baseline]) + " mm, HMM " + fmt(1000 * r.rmse[0]) + " mm";
        po.width = 760;
        po.height = 620;
        po.unit = "mm";
        po.unit_scale = 1000;
        po.demonstration_label = "training demonstrations";
        po.reference_label = "held-out demonstrations";
        po.result_label = "ProMP from the first held-out start";
        if (write_docs) {
          fs::create_directories(fs::path(docs) / "images");
          sinks::write_png(fs::path(docs) / "images" / ("learning_" + r.shape + ".png"),
                           sinks::render_trajectory_plot(d, po));
        }
        sinks::TrajectoryPlotOptions small = po;
        small.title = r.shape + ": " + fmt(1000 * r.rmse[shown]) + " mm (mean " + fmt(1000 * r.rmse[baseline]) + ")";
        small.width = 420;
        small.height = 400;
        small.demonstration_label = "train";
        small.reference_label = "held out";
        small.result_label = "ProMP from start";
        d.others[0].first = "mean";
        d.others[1].first = "HMM";
        tiles.push_back(sinks::render_trajectory_plot(d, small));
      }
    }
    if (!tiles.empty() && write_docs) {
      const int cols = 4, rows_n = int((tiles.size() + cols - 1) / cols), w = tiles[0].width, h = tiles[0].height;
      ColorImage grid(cols * w, rows_n * h, 255);
      for (std::size_t k = 0; k < tiles.size(); ++k) {
        const int gx = int(k) % cols, gy = int(k) / cols;
        for (int y = 0; y < h; ++y)
          std::copy(tiles[k].row(y), tiles[k].row(y) + 3 * w, grid.row(gy * h + y) + 3 * gx * w);
      }
      sinks::write_png(fs::path(docs) / "images" / "learning_lasa_overview.png", grid);
    }

    // The table, RMSE along the DTW path in millimetres, mean over the held-out demonstrations.
    std::ostringstream t;
    t << lasa::lasa_table(rows);
    std::cout << "\n" << t.str();
    if (write_docs) {
      const fs::path md = fs::path(docs) / "learning.md";
      replace_block(md, t.str());
      std::cout << "wrote " << md.string() << "\n";
    }
  } catch (const Error& e) {
    std::cerr << "lasa_experiment: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
