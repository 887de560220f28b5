// libFuzzer target: robot YAML text → parse_robot (analysis/io/robot_file.hpp),
// then forward kinematics and the feasible ψ arcs of the loaded robot, which
// must stay finite for every robot the loader accepts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "analysis/redundancy/arcs.hpp"
#include "analysis/core/input_error.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "analysis/io/robot_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using swivel::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  swivel::Robot robot;
  try {
    robot = swivel::parse_robot(text, "<fuzz>");
  } catch (const swivel::InputError& e) {
    swivel::fuzz::check_message(e.what(), "<fuzz>:");
    return 0;
  }
  for (double d : {robot.d_bs_m, robot.d_se_m, robot.d_ew_m, robot.d_wf_m})
    require(std::isfinite(d) && d > 0, "a length is not finite and positive");
  require(robot.lower_rad.allFinite() && robot.upper_rad.allFinite(), "limits not finite");
  require((robot.lower_rad.array() < robot.upper_rad.array()).all(), "lower >= upper");
  require(robot.max_speed_rad_s.allFinite() && robot.joint_stiffness_nm_per_rad.allFinite(), "speeds/stiffness not finite");
  require(robot.tool.R.allFinite() && robot.tool.p.allFinite(), "tool not finite");
  for (const swivel::ShapeSpec& t : robot.tool_shapes) {
    require(t.pose.R.allFinite() && t.pose.p.allFinite() && t.size_m.allFinite(), "tool shape pose not finite");
    require(std::isfinite(t.radius_m) && std::isfinite(t.length_m) && t.mesh_scale > 0, "tool shape size not finite");
  }

  // The accepted robot must compute: FK at the middle of the limits, and the
  // arcs of that pose (which is reachable, so some ψ is feasible).
  const swivel::Joints q = 0.5 * (robot.lower_rad + robot.upper_rad);
  const swivel::Pose flange = swivel::flange_pose(robot, q);
  require(flange.R.allFinite() && flange.p.allFinite(), "fk not finite");
  const swivel::FeasibleArcs arcs = swivel::feasible_arcs(robot, flange);
  for (const auto& c : arcs.gc)
    for (const auto& a : c.all) require(std::isfinite(a.lo) && std::isfinite(a.hi) && a.lo <= a.hi, "arc not finite");
  return 0;
}
