// A tool path: flange poses with their arc length, and its placement.
#pragma once

#include <vector>

#include "analysis/core/types.hpp"

namespace swivel {

struct Path {
  std::vector<Pose> poses;  // flange poses, in order
  std::vector<double> s_m;  // arc length of the positions from the first point
  // Tool speed per point (m/s) when the path file gives one; empty: the
  // study's tool_speed_m_s everywhere (analysis/io/path_file.hpp).
  std::vector<double> speed_m_s;
};

// n >= 2 equally spaced points from a to b with one fixed orientation.
Path line_path(const Vec3& a, const Vec3& b, int n, const Mat3& R);
// The waypoints as given, each with its orientation.
Path waypoint_path(const std::vector<Vec3>& points, const std::vector<Mat3>& rotations);

// The path moved so that its first point lies at (x, ·, z): seed 000 §5.2.3
// places the path at every cell (x, z) of the map, y unchanged.
Path placed_at(const Path& path, double x_m, double z_m);
// The rigid motion that takes path `from` to its placed copy `to` (both
// from placed_at): x → R x + p with R, p from their first poses.
Pose path_motion(const Path& from, const Path& to);
// The general placement of a distributed search (issue 17): the path turned
// by yaw about the vertical through its first point (positions and
// orientations: p' = p0 + Rz(yaw)(p - p0), R' = Rz(yaw) R — the robot base
// turned by -yaw relative to the workpiece), then moved so that its first
// point lies at `first_point`. yaw = 0 and first_point.y() = the path's own
// y give exactly placed_at(path, x, z).
Path placed_at(const Path& path, const Vec3& first_point, double yaw_rad);

}  // namespace swivel
