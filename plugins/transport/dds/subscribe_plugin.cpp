// Plugin export of dds.subscribe.
#include "perspecta/dds/subscribe_node.hpp"
#include "perspecta/plugin.hpp"

PERSPECTA_PLUGIN(perspecta::dds::DdsSubscribe, "dds.subscribe", "1.0.0")
