#include <perspecta/plugin.hpp>
#include "straight_line_tracer.hpp"
PERSPECTA_PLUGIN(StraightLineTracer, "example.straight_line", "1.0.0")
