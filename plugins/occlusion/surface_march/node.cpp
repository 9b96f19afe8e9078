#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/plugin.hpp"

PERSPECTA_PLUGIN(perspecta::occlusion::SurfaceMarchTracer, "occlusion.surface_march", "1.0.0")
