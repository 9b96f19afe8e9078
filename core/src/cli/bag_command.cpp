#include "bag_command.hpp"

#include <iostream>

#include <CLI/CLI.hpp>

#include "perspecta/rosbag2/bag_info.hpp"

namespace perspecta::core {

void add_bag_command(CLI::App& app, BagCommand& command) {
  command.bag = app.add_subcommand("bag", "inspect ROS 2 bags (.mcap, .db3, bag folders)");
  command.bag->require_subcommand(1);
  command.info = command.bag->add_subcommand("info", "topics, types, counts and duration (as `ros2 bag info`)");
  command.info->add_option("bag", command.path, "bag folder, .mcap or .db3 file")->required();
}

int run_bag_command(const BagCommand& command) {
  try {
    std::cout << rosbag2::format_bag_info(rosbag2::bag_info(command.path));
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "perspecta bag info: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace perspecta::core
