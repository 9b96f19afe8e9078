// Plugin export of dds.publish.
#include "perspecta/dds/publish_node.hpp"
#include "perspecta/plugin.hpp"

PERSPECTA_PLUGIN(perspecta::dds::DdsPublish, "dds.publish", "1.0.0")
