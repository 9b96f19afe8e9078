#include "perspecta/occlusion/surface_march_tracer.hpp"
#include "perspecta/testing/conformance/occlusion_tracer.hpp"

using perspecta::ParamValue;
using perspecta::occlusion::SurfaceMarchTracer;
using perspecta::testing::conformance::OcclusionTracerConformance;
using perspecta::testing::conformance::TracerCase;

INSTANTIATE_TEST_SUITE_P(
    SurfaceMarch, OcclusionTracerConformance,
    ::testing::Values(TracerCase{"defaults", [] { return std::make_unique<SurfaceMarchTracer>(); }, {}},
                      TracerCase{"coarse_pixels",
                                 [] { return std::make_unique<SurfaceMarchTracer>(); },
                                 {{"pixel_mrad", ParamValue(4.0)}, {"delta_m", ParamValue(0.05)}}}),
    perspecta::testing::conformance::tracer_case_name);
