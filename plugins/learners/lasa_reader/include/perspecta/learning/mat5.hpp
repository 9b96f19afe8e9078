// A bounded reader for MATLAB level-5 MAT-files (the format LASA's .mat files use),
// written for hostile input: every declared size is checked against the bytes that are
// really there before anything is allocated, compressed elements are inflated into a
// buffer of the size their own tag declares (capped), nesting depth is limited, and the
// whole file must parse (a truncated or corrupt element anywhere is refused, even in a
// variable nobody reads). Format: MathWorks, "MAT-File Format" (level 5), little-endian
// files only. Numeric, cell and struct arrays are decoded; other classes (char, sparse,
// objects) are skipped by their element size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace perspecta::learning {

struct MatArray {
  enum class Kind { numeric, cell, structure, other };
  Kind kind = Kind::other;
  int class_id = 0;  // mxCLASS: 1 cell, 2 struct, 6 double, 7 single, 8..15 integers
  bool complex = false;
  std::string name;
  std::vector<std::int64_t> dims;
  std::vector<double> real;            // numeric: column-major values, converted to double
  std::vector<MatArray> cells;         // cell: column-major elements
  std::vector<std::string> fields;     // struct: field names
  std::vector<MatArray> field_values;  // struct: element e, field f at [e * fields.size() + f]

  std::size_t count() const;  // product of dims
  // Field `field` of struct element `element`, or nullptr.
  const MatArray* field(const std::string& field, std::size_t element = 0) const;
};

// Limits that keep a hostile file from taking memory or stack (the readers' rule: at most
// 4x the file + 256 MB before a refusal): an inflated element may be at most
// `max_inflated_bytes`, a file may hold at most `max_values` numbers (8 bytes each in
// memory, whatever their type in the file) and `max_arrays` arrays, nested at most
// `max_depth` levels. The defaults are far above what the LASA files hold (1 MB inflated,
// 50,000 numbers, 40 arrays).
struct Mat5Limits {
  std::size_t max_inflated_bytes = std::size_t(64) << 20;
  std::size_t max_values = std::size_t(8) << 20;
  std::size_t max_arrays = 100000;
  int max_depth = 32;
};

// The top-level variables of a MAT-file held in memory. `what` names the input in errors
// (the file name). Throws InvalidInput naming `what`, the byte offset and the problem.
std::vector<MatArray> parse_mat5(const std::uint8_t* data, std::size_t size, const std::string& what,
                                 const Mat5Limits& limits = {});
// The same for a file on disk.
std::vector<MatArray> read_mat5(const std::filesystem::path& file, const Mat5Limits& limits = {});

}  // namespace perspecta::learning
