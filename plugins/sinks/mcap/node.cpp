// Plugin export of sink.mcap.
#include "perspecta/plugin.hpp"
#include "perspecta/sinks/mcap_sink.hpp"

PERSPECTA_PLUGIN(perspecta::sinks::McapSink, "sink.mcap", "1.0.0")
