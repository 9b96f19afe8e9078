// Plugin export of sink.foxglove.
#include "perspecta/plugin.hpp"
#include "perspecta/sinks/foxglove_sink.hpp"

PERSPECTA_PLUGIN(perspecta::sinks::FoxgloveSink, "sink.foxglove", "1.0.0")
