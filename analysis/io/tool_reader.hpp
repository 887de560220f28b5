// The `tool:` block of a robot file or a study file (assets/robots/iiwa7.yaml):
//   tool:
//     position_m: [x, y, z]     # flange → tool centre point, |x|, |y|, |z| <= 10 m
//     rpy_deg: [r, p, y]
//     collision: SHAPE | [SHAPE, ...]   # optional, in the flange frame (shape_reader.hpp)
// Every problem is one InputError "FILE:LINE: KEY: problem (allowed: ...)".
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "analysis/io/yaml_reader.hpp"
#include "analysis/model/robot.hpp"

namespace swivel {

struct ToolSpec {
  Pose tcp;                      // flange → TCP
  std::vector<ShapeSpec> shapes;  // the collision shapes, flange frame; empty without `collision`
};

// Reads the mapping `n` (the value of `tool:`); mesh files relative to the
// folder of r.file (`file_kind` names that file in messages: "the study file").
ToolSpec read_tool(const YamlReader& r, const YAML::Node& n, const std::string& file_kind = "the robot file");

// The robot with that tool: TCP and collision shapes both replaced.
void apply_tool(Robot& robot, const ToolSpec& tool);

}  // namespace swivel
