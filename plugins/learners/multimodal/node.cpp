// Plugin export of learner.multimodal: demonstrations clustered into modes, one model per mode.
#include "perspecta/plugin.hpp"
#include "perspecta/learning/multimodal_node.hpp"

PERSPECTA_PLUGIN(perspecta::MultimodalLearner, "learner.multimodal", "1.0.0")
