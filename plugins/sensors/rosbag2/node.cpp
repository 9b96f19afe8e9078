// Plugin export of sensor.rosbag2.
#include "perspecta/plugin.hpp"
#include "perspecta/sensors/rosbag2_player.hpp"

PERSPECTA_PLUGIN(perspecta::sensors::Rosbag2Player, "sensor.rosbag2", "1.0.0")
