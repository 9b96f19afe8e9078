// head_pose.smooth plugin export (the node lives in smooth_algo: smooth_node.hpp).
#include "perspecta/head_pose/smooth_node.hpp"
#include "perspecta/plugin.hpp"

PERSPECTA_PLUGIN(perspecta::head_pose::SmoothNode, "head_pose.smooth", "1.0.0")
