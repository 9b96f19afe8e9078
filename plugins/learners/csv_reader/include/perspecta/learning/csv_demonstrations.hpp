// CSV demonstrations: one file per demonstration, a header row naming the columns, one
// row per sample, comma-separated numbers. A time column (default "t") gives the time
// stamps in seconds; when the file has no such column, samples are 1 / rate_hz apart. Blank lines and lines
// starting with '#' are skipped. This is also the format sink.trajectory writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/messages/trajectory.hpp"

namespace perspecta::learning {

struct CsvDemoOptions {
  std::string time_column = "t";      // "" = no time column
  std::vector<std::string> columns;   // columns to read, in this order; empty = all but the time column
  double scale = 1.0;                 // multiplies the coordinates (0.001: millimetres to metres)
  double rate_hz = 30.0;              // when the file has no time column (demos.csv's described default)
};

// Throws InvalidInput naming the file (and line) for a missing or unreadable file, an
// empty file, an unknown column, a row with the wrong number of fields, a field that is
// not a number, or non-increasing time stamps.
Trajectory read_csv_demonstration(const std::filesystem::path& file, const CsvDemoOptions& options = {});

// A file, or every *.csv file of a folder in name order.
std::vector<std::filesystem::path> csv_files(const std::filesystem::path& file_or_folder);

}  // namespace perspecta::learning
