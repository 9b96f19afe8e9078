// Plugin export of sensor.reproject.
#include "perspecta/plugin.hpp"
#include "perspecta/sensors/reproject_node.hpp"

PERSPECTA_PLUGIN(perspecta::sensors::ReprojectNode, "sensor.reproject", "1.0.0")
