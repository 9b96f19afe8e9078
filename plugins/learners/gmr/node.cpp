// Plugin export of learner.gmr: Gaussian mixture regression over the demonstrations' phase.
#include "perspecta/plugin.hpp"
#include "perspecta/learning/gmr_node.hpp"

PERSPECTA_PLUGIN(perspecta::GmrLearner, "learner.gmr", "1.0.0")
