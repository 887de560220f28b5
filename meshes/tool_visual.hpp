// The tool the robot file gives (Robot::tool_shapes, issue 15) in the
// picture: each collision shape as a grey part on the flange (body 7), so
// that what collides as `tool` is what is drawn. Added by
// builtin_iiwa_visual() and load_urdf_visual(); nothing without a tool shape.
#pragma once

#include "analysis/model/robot.hpp"
#include "meshes/robot_visual.hpp"

namespace swivel {

// Appends one part named "tool" per shape. A mesh file that cannot be read:
// InputError "FILE:LINE: KEY: cannot read mesh ..." (the robot file's line).
void add_tool_visual(RobotVisual& visual, const Robot& robot);

}  // namespace swivel
