#include "perspecta/learning/lasa.hpp"

#include <cmath>
#include <string>

#include "perspecta/errors.hpp"
#include "perspecta/learning/mat5.hpp"

namespace perspecta::learning {

namespace {

const MatArray& real_matrix(const MatArray* v, const std::string& where, const std::string& name) {
  if (!v) throw InvalidInput(where + ": field '" + name + "' is missing");
  if (v->kind != MatArray::Kind::numeric || v->complex || v->dims.size() != 2)
    throw InvalidInput(where + ": field '" + name + "' is not a real numeric matrix");
  return *v;
}

}  // namespace

std::vector<Trajectory> read_lasa(const std::filesystem::path& file, double scale) {
  const std::string fname = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InvalidInput(fname + ": no such file (LASA .mat expected)");
  if (!(scale > 0) || !std::isfinite(scale)) throw InvalidInput(fname + ": scale must be positive");
  // The whole file is parsed and checked, also the variables and fields read below do not use.
  const std::vector<MatArray> vars = read_mat5(file);
  const MatArray* demos = nullptr;
  for (const MatArray& v : vars)
    if (v.name == "demos") {
      demos = &v;
      break;
    }
  if (!demos) throw InvalidInput(fname + ": no variable 'demos' (a LASA file holds a 1xN cell array of structs)");
  const bool cell = demos->kind == MatArray::Kind::cell;
  if (!cell && demos->kind != MatArray::Kind::structure)
    throw InvalidInput(fname + ": 'demos' is neither a cell array nor a struct array");
  const std::size_t count = demos->count();
  if (count == 0) throw InvalidInput(fname + ": 'demos' is empty");

  std::vector<Trajectory> out;
  const std::string stem = file.stem().string();
  for (std::size_t i = 0; i < count; ++i) {
    const std::string where = fname + ": demos{" + std::to_string(i + 1) + "}";
    const MatArray* s = cell ? &demos->cells[i] : demos;
    const std::size_t element = cell ? 0 : i;
    if (s->kind != MatArray::Kind::structure || s->count() == 0) throw InvalidInput(where + ": not a struct");
    const MatArray* t = s->field("t", element);
    const MatArray* dt = s->field("dt", element);
    const MatArray& pos = real_matrix(s->field("pos", element), where, "pos");
    const std::size_t D = std::size_t(pos.dims[0]), T = std::size_t(pos.dims[1]);
    const std::vector<double>& p = pos.real;
    if (D < 1 || D > 3 || T < 2)
      throw InvalidInput(where + ": 'pos' is " + std::to_string(D) + "x" + std::to_string(T) +
                         ", expected D x T with D in 1..3 and T >= 2");
    Trajectory tr;
    tr.name = stem + " #" + std::to_string(i);
    const char* names[] = {"x", "y", "z"};
    for (std::size_t d = 0; d < D; ++d) tr.dims.emplace_back(names[d]);
    tr.samples.resize(Eigen::Index(T), Eigen::Index(D));
    for (std::size_t n = 0; n < T; ++n)
      for (std::size_t d = 0; d < D; ++d) {
        const double v = p[d + n * D];
        if (!std::isfinite(v)) throw InvalidInput(where + ": 'pos' holds NaN or infinite values");
        tr.samples(Eigen::Index(n), Eigen::Index(d)) = v * scale;
      }
    if (t && t->count() != 0) {
      const std::vector<double>& tv = real_matrix(t, where, "t").real;
      if (tv.size() != T)
        throw InvalidInput(where + ": 't' has " + std::to_string(tv.size()) + " values for " + std::to_string(T) +
                           " samples");
      tr.t = tv;
    } else if (dt && dt->count() != 0) {
      const std::vector<double>& d = real_matrix(dt, where, "dt").real;
      if (d.empty() || !(d[0] > 0)) throw InvalidInput(where + ": 'dt' must be a positive scalar");
      for (std::size_t n = 0; n < T; ++n) tr.t.push_back(double(n) * d[0]);
    } else {
      throw InvalidInput(where + ": neither 't' nor 'dt' is present");
    }
    for (std::size_t n = 0; n < T; ++n) {
      if (!std::isfinite(tr.t[n])) throw InvalidInput(where + ": 't' holds NaN or infinite values");
      if (n > 0 && !(tr.t[n] > tr.t[n - 1]))
        throw InvalidInput(where + ": 't' does not increase at sample " + std::to_string(n));
    }
    out.push_back(std::move(tr));
  }
  return out;
}

}  // namespace perspecta::learning
