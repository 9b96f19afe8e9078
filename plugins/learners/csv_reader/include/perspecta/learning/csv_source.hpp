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
    // Bound in place into the reader's options (their defaults are CsvDemoOptions').
    learning::CsvDemoOptions& o = options_;
    const learning::CsvDemoOptions d;
    s.param(o.time_column, "time_column", "name of the time column in seconds (empty: none)", d.time_column);
    s.param(o.columns, "columns", "coordinate columns in order (empty: all but the time column)", d.columns);
    s.param(o.scale, "scale", "factor applied to the coordinates (0.001: millimetres to metres)", d.scale)
        .range(1e-12, 1e12);
    s.param(o.rate_hz, "rate_hz", "sample rate when there is no time column", d.rate_hz).range(1e-9, 1e9);
    declare_demonstrations(s, "the selected demonstrations", "the demonstrations not selected",
                           "indices (0-based, in file order) of the demonstrations to emit; empty = all");
  }

  void open(Context& c) override {
    std::vector<Trajectory> all;
    for (const auto& f : learning::csv_files(path_)) {
      all.push_back(learning::read_csv_demonstration(f, options_));
      if (all.back().dims != all.front().dims)
        throw InvalidInput(f.string() + ": columns differ from those of " + all.front().name);
    }
    set_demonstrations(c, std::move(all), path_);
  }

  // What every file is read with: what the parameters bound.
  const learning::CsvDemoOptions& options() const { return options_; }

 private:
  std::string path_;
  learning::CsvDemoOptions options_;   // the parameters, bound in place (their defaults are the struct's)
};

}  // namespace perspecta
