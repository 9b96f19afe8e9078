// demos.csv: a source node emitting demonstrations read from CSV files.
#pragma once

#include "perspecta/learning/csv_demonstrations.hpp"
#include "perspecta/learning/demonstration_source.hpp"

namespace perspecta {

class CsvDemoSource : public learning::DemonstrationSource {
 public:
  void setup(Spec& s) override {
    s.describe(
        "Demonstrations from CSV files (one file per demonstration, or a folder of them in name order; a header row "
        "names the columns). Emits, on the first tick, the selected demonstrations and the others, then ends.");
    s.param(path_, "path", "a CSV file or a folder of *.csv files", "").required().input_path();
    s.param(time_column_, "time_column", "name of the time column in seconds (empty: none)", "t");
    s.param(columns_, "columns", "coordinate columns in order (empty: all but the time column)",
            std::vector<std::string>{});
    s.param(scale_, "scale", "factor applied to the coordinates (0.001: millimetres to metres)", 1.0)
        .range(1e-12, 1e12);
    s.param(rate_hz_, "rate_hz", "sample rate when there is no time column", 30.0).range(1e-9, 1e9);
    declare_demonstrations(s, "the selected demonstrations", "the demonstrations not selected",
                           "indices (0-based, in file order) of the demonstrations to emit; empty = all");
  }

  void open(Context& c) override {
    learning::CsvDemoOptions o;
    o.time_column = time_column_;
    o.columns = columns_;
    o.scale = scale_;
    o.rate_hz = rate_hz_;
    std::vector<Trajectory> all;
    for (const auto& f : learning::csv_files(path_)) {
      all.push_back(learning::read_csv_demonstration(f, o));
      if (all.back().dims != all.front().dims)
        throw InvalidInput(f.string() + ": columns differ from those of " + all.front().name);
    }
    set_demonstrations(c, std::move(all), path_);
  }

 private:
  std::string path_, time_column_ = "t";
  std::vector<std::string> columns_;
  double scale_ = 1.0, rate_hz_ = 30.0;
};

}  // namespace perspecta
