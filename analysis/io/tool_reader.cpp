#include "analysis/io/tool_reader.hpp"

#include <filesystem>

#include "analysis/io/shape_reader.hpp"
#include "analysis/linalg/rotation.hpp"

namespace swivel {

ToolSpec read_tool(const YamlReader& r, const YAML::Node& tool, const std::string& file_kind) {
  constexpr double kDeg = kPi / 180.0;
  r.only_keys(tool, "tool", {"position_m", "rpy_deg", "collision"});
  ToolSpec t;
  const Vec3 p = r.vector<3>(r.need(tool, "tool", "position_m"), "tool.position_m");
  if (p.cwiseAbs().maxCoeff() > 10.0) r.fail(tool["position_m"], "tool.position_m", "out of range", "|x|, |y|, |z| <= 10 m");
  const Vec3 rpy = r.vector<3>(r.need(tool, "tool", "rpy_deg"), "tool.rpy_deg");
  t.tcp = Pose{rotation_from_rpy(rpy * kDeg), p};
  // The tool's collision shape (issue 15), in the flange frame: one shape
  // or a list, in the environment file's obstacle syntax.
  if (const YAML::Node c = tool["collision"]) {
    const std::string dir = std::filesystem::path(r.file).parent_path().string();
    auto one = [&](const YAML::Node& n, const std::string& where) {
      r.only_keys(n, where, shape_keys());
      t.shapes.push_back(read_shape(r, n, where, dir, file_kind));
    };
    if (c.IsSequence()) {
      if (c.size() == 0 || c.size() > 64) r.fail(c, "tool.collision", "must list 1 to 64 shapes", "a shape or a list of 1..64 shapes");
      for (size_t i = 0; i < c.size(); ++i) one(c[i], "tool.collision[" + std::to_string(i) + "]");
    } else if (c.IsMap()) {
      one(c, "tool.collision");
    } else {
      r.fail(c, "tool.collision", "must be a shape or a list of shapes", "box, cylinder, sphere, mesh with position_m, rpy_deg");
    }
  }
  return t;
}

void apply_tool(Robot& robot, const ToolSpec& tool) {
  robot.tool = tool.tcp;
  robot.has_tool = true;
  robot.tool_shapes = tool.shapes;
}

}  // namespace swivel
