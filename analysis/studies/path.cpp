#include "analysis/studies/path.hpp"

namespace swivel {
namespace {

void fill_arc_length(Path& p) {
  p.s_m.assign(p.poses.size(), 0.0);
  for (size_t k = 1; k < p.poses.size(); ++k) p.s_m[k] = p.s_m[k - 1] + (p.poses[k].p - p.poses[k - 1].p).norm();
}

}  // namespace

Path line_path(const Vec3& a, const Vec3& b, int n, const Mat3& R) {
  Path p;
  for (int k = 0; k < n; ++k) p.poses.push_back({R, a + (b - a) * (n > 1 ? double(k) / (n - 1) : 0.0)});
  fill_arc_length(p);
  return p;
}

Path waypoint_path(const std::vector<Vec3>& points, const std::vector<Mat3>& rotations) {
  Path p;
  for (size_t k = 0; k < points.size(); ++k) p.poses.push_back({rotations[k], points[k]});
  fill_arc_length(p);
  return p;
}

Pose path_motion(const Path& from, const Path& to) {
  return compose(to.poses.front(), inverse(from.poses.front()));
}

Path placed_at(const Path& path, double x_m, double z_m) {
  Path out = path;
  if (path.poses.empty()) return out;
  const Vec3 shift(x_m - path.poses[0].p.x(), 0.0, z_m - path.poses[0].p.z());
  for (auto& pose : out.poses) pose.p += shift;
  return out;
}

Path placed_at(const Path& path, const Vec3& first_point, double yaw_rad) {
  Path out = path;
  if (path.poses.empty()) return out;
  const Vec3 p0 = path.poses[0].p;
  if (yaw_rad != 0) {
    const Mat3 Rz = Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix();
    for (auto& pose : out.poses) {
      pose.p = p0 + Rz * (pose.p - p0);
      pose.R = Rz * pose.R;
    }
  }
  // The same arithmetic as placed_at(path, x, z): a zero shift adds +0.
  const Vec3 shift(first_point.x() - p0.x(), first_point.y() - p0.y(), first_point.z() - p0.z());
  for (auto& pose : out.poses) pose.p += shift;
  return out;
}

}  // namespace swivel
