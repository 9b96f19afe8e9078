#include "perspecta/learning/trajectory_convert.hpp"

#include <algorithm>
#include <cctype>

namespace perspecta::learning {

Demonstration to_demonstration(const Trajectory& t) {
  Demonstration d;
  d.name = t.name;
  d.x = t.samples;
  d.t = Eigen::Map<const Eigen::VectorXd>(t.t.data(), Eigen::Index(t.t.size()));
  return d;
}

std::vector<Demonstration> to_demonstrations(const std::vector<Trajectory>& t) {
  std::vector<Demonstration> d;
  for (const auto& x : t) d.push_back(to_demonstration(x));
  return d;
}

std::vector<std::string> columns_of(const std::vector<Trajectory>& t) {
  return t.empty() ? std::vector<std::string>{} : t.front().dims;
}

Trajectory to_trajectory(const Demonstration& d, std::vector<std::string> dims) {
  Trajectory t;
  t.name = d.name;
  t.dims = std::move(dims);
  t.t.assign(d.t.data(), d.t.data() + d.t.size());
  t.samples = d.x;
  return t;
}

std::vector<int> angle_columns(const std::vector<std::string>& dims) {
  std::vector<int> out;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    std::string s = dims[i];
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (s == "roll" || s == "pitch" || s == "yaw") out.push_back(int(i));
  }
  return out;
}

}  // namespace perspecta::learning
