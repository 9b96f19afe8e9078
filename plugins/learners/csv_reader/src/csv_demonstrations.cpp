#include "perspecta/learning/csv_demonstrations.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::learning {

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

Trajectory read_csv_demonstration(const std::filesystem::path& file, const CsvDemoOptions& o) {
  const std::string fname = file.string();
  if (!(o.scale > 0) || !std::isfinite(o.scale)) throw InvalidInput(fname + ": scale must be positive");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InvalidInput(fname + ": cannot open CSV demonstration (no such file)");
  TextLines in(file, "CSV demonstration");  // every line checked to be UTF-8
  std::string line;
  int lineno = 0;
  std::vector<std::string> header;
  while (in.next(line)) {
    lineno = in.number();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    header = split(t);
    break;
  }
  if (header.empty()) throw InvalidInput(fname + ": empty file (a header row naming the columns was expected)");
  for (const auto& h : header)
    if (h.empty()) throw InvalidInput(fname + ":" + std::to_string(lineno) + ": empty column name in the header");
  auto find = [&](const std::string& name) -> int {
    auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : int(it - header.begin());
  };
  auto list = [&] {
    std::string s;
    for (const auto& h : header) s += (s.empty() ? "" : ", ") + h;
    return s;
  };
  int tcol = -1;
  if (!o.time_column.empty()) tcol = find(o.time_column);   // absent: samples 1 / rate_hz apart
  std::vector<int> cols;
  std::vector<std::string> names;
  if (o.columns.empty()) {
    for (int c = 0; c < int(header.size()); ++c)
      if (c != tcol) {
        cols.push_back(c);
        names.push_back(header[std::size_t(c)]);
      }
  } else {
    for (const auto& name : o.columns) {
      const int c = find(name);
      if (c < 0) throw InvalidInput(fname + ": no column " + quoted_text(name) + " (columns: " + quoted_text(list(), 400) + ")");
      cols.push_back(c);
      names.push_back(name);
    }
  }
  if (cols.empty()) throw InvalidInput(fname + ": no coordinate columns besides the time column");

  std::vector<std::vector<double>> rows;
  std::vector<double> times;
  while (in.next(line)) {
    lineno = in.number();
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> f = split(t);
    const std::string where = fname + ":" + std::to_string(lineno);
    if (f.size() != header.size())
      throw InvalidInput(where + ": " + std::to_string(f.size()) + " fields, the header has " +
                         std::to_string(header.size()) + " (truncated or malformed row?)");
    std::vector<double> v(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
      char* end = nullptr;
      errno = 0;
      v[k] = std::strtod(f[k].c_str(), &end);
      if (f[k].empty() || end != f[k].c_str() + f[k].size() || errno == ERANGE || !std::isfinite(v[k]))
        throw InvalidInput(where + ": column " + quoted_text(header[k]) + ": " + quoted_text(f[k]) +
                           " is not a finite number");
    }
    std::vector<double> r;
    for (int c : cols) r.push_back(v[std::size_t(c)] * o.scale);
    rows.push_back(std::move(r));
    times.push_back(tcol >= 0 ? v[std::size_t(tcol)] : double(rows.size() - 1) / o.rate_hz);
    if (times.size() > 1 && !(times.back() > times[times.size() - 2]))
      throw InvalidInput(where + ": time " + quoted_text(f[std::size_t(std::max(tcol, 0))]) + " does not increase");
  }
  if (rows.empty()) throw InvalidInput(fname + ": no data rows after the header");
  Trajectory tr;
  tr.name = file.stem().string();
  tr.dims = names;
  tr.t = times;
  tr.samples.resize(Eigen::Index(rows.size()), Eigen::Index(cols.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < cols.size(); ++c) tr.samples(Eigen::Index(r), Eigen::Index(c)) = rows[r][c];
  return tr;
}

std::vector<std::filesystem::path> csv_files(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  if (fs::is_regular_file(p)) return {p};
  if (!fs::is_directory(p)) throw InvalidInput(p.string() + ": no such file or folder");
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(p))
    if (e.is_regular_file() && e.path().extension() == ".csv") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  if (out.empty()) throw InvalidInput(p.string() + ": folder holds no .csv files");
  return out;
}

}  // namespace perspecta::learning
