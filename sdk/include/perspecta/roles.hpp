#pragma once

#include "perspecta/roles/evaluator.hpp"
#include "perspecta/roles/head_object_table.hpp"
#include "perspecta/roles/head_pose_estimator.hpp"
#include "perspecta/roles/occlusion_tracer.hpp"
#include "perspecta/roles/sensor_driver.hpp"
#include "perspecta/roles/sink.hpp"
#include "perspecta/roles/source.hpp"
#include "perspecta/roles/spatial_judge.hpp"
#include "perspecta/roles/tracker.hpp"
#include "perspecta/roles/trajectory_learner.hpp"
