#include "perspecta/eval/perception_eval.hpp"
#include "perspecta/plugin.hpp"

PERSPECTA_PLUGIN(perspecta::eval::PerceptionEvaluator, "eval.perception", "1.0.0")
