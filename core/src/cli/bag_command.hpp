// `perspecta bag info FILE`: a ROS 2 bag's topics, types, counts and time span.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace perspecta::core {

struct BagCommand {
  CLI::App* bag = nullptr;
  CLI::App* info = nullptr;
  std::string path;
};

void add_bag_command(CLI::App& app, BagCommand& command);
// Prints the information; 0 on success, 2 (message on stderr) for a missing or damaged bag.
int run_bag_command(const BagCommand& command);

}  // namespace perspecta::core
