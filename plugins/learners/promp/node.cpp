// Plugin export of learner.promp: the mean of a probabilistic movement primitive.
#include "perspecta/plugin.hpp"
#include "perspecta/learning/promp_node.hpp"

PERSPECTA_PLUGIN(perspecta::PrompLearner, "learner.promp", "1.0.0")
