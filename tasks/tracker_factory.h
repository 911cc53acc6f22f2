#pragma once
// The tool-pose controller a scenario names (`controller.type`), built for a robot and tool.
#include <memory>

#include "controllers/pose_tracker.h"
#include "kinematics/robots.h"
#include "scenario/scenario.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

// Throws std::invalid_argument for parameters a controller rejects (the message names them).
std::unique_ptr<controllers::PoseTracker> make_pose_tracker(const scenario::Scenario& s,
                                                            const kinematics::RobotSpec& robot,
                                                            const tool::ToolModel& tool);

}  // namespace testbed::tasks
