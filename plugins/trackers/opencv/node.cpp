// Plugin export of tracker.opencv (CSRT / KCF from OpenCV contrib).
#include "perspecta/plugin.hpp"
#include "perspecta/tracking/opencv_tracker.hpp"

PERSPECTA_PLUGIN(perspecta::tracking::OpenCvTrackerNode, "tracker.opencv", "1.1.0")
