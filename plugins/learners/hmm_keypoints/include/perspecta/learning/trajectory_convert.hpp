// Between the SDK's Trajectory message and the learner's plain Demonstration.
#pragma once

#include <vector>

#include "perspecta/learning/observations.hpp"
#include "perspecta/messages/trajectory.hpp"

namespace perspecta::learning {

Demonstration to_demonstration(const Trajectory& t);
std::vector<Demonstration> to_demonstrations(const std::vector<Trajectory>& t);
// The column names of the first trajectory (empty for none).
std::vector<std::string> columns_of(const std::vector<Trajectory>& t);
Trajectory to_trajectory(const Demonstration& d, std::vector<std::string> dims);
// Column indices whose names are angles (roll, pitch, yaw; case-insensitive).
std::vector<int> angle_columns(const std::vector<std::string>& dims);

}  // namespace perspecta::learning
