#include <perspecta/testing/conformance/occlusion_tracer.hpp>
#include "straight_line_tracer.hpp"
using perspecta::testing::conformance::OcclusionTracerConformance;
using perspecta::testing::conformance::TracerCase;
INSTANTIATE_TEST_SUITE_P(StraightLine, OcclusionTracerConformance,
    ::testing::Values(TracerCase{"defaults", [] { return std::make_unique<StraightLineTracer>(); }, {}},
                      TracerCase{"thin", [] { return std::make_unique<StraightLineTracer>(); },
                                 {{"radius_m", perspecta::ParamValue(0.005)}}}),
    perspecta::testing::conformance::tracer_case_name);
