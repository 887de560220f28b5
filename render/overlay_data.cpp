#include "render/overlay_data.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/arcs.hpp"
#include "analysis/manipulability.hpp"
#include "analysis/stiffness.hpp"

namespace swivel {

Vec3 ElbowCircle::point(double psi_rad) const {
  const Vec3 e1 = normal.cross(zero_dir);
  return centre + radius_m * (std::cos(psi_rad) * zero_dir + std::sin(psi_rad) * e1);
}

std::optional<ElbowCircle> elbow_circle(const Robot& robot, const SwivelForms& forms, int gc, double psi) {
  if (forms.reach != Reach::Ok) return std::nullopt;
  const double sw = forms.shoulder_wrist_m;
  // Law of cosines in the S–E–W triangle: the angle α at S.
  const double cos_a = std::clamp(
      (robot.d_se_m * robot.d_se_m + sw * sw - robot.d_ew_m * robot.d_ew_m) / (2.0 * robot.d_se_m * sw), -1.0, 1.0);
  ElbowCircle c;
  c.normal = forms.u_sw;
  c.centre = forms.shoulder + robot.d_se_m * cos_a * forms.u_sw;
  c.radius_m = robot.d_se_m * std::sqrt(std::max(0.0, 1.0 - cos_a * cos_a));
  c.psi = psi;
  if (!(c.radius_m > 1e-9)) return std::nullopt;
  const IkSolution zero = joints_at(robot, forms, 0.0, gc);
  const Vec3 e = fk(robot, zero.q).elbow - c.centre;
  const Vec3 d = e - e.dot(c.normal) * c.normal;
  if (!(d.norm() > 1e-12)) return std::nullopt;
  c.zero_dir = d.normalized();
  return c;
}

OverlayData overlay_from_kinematics(const Robot& robot, const Joints& q, PsiReference ref) {
  OverlayData o;
  const ArmFrames a = fk(robot, q);
  o.shoulder = a.shoulder;
  o.elbow = a.elbow;
  o.wrist = a.wrist;
  o.flange = a.flange();
  const SwivelForms forms = swivel_forms(robot, o.flange, ref);
  const SwivelState st = swivel_state(robot, q, ref);
  o.elbow_circle = elbow_circle(robot, forms, st.gc, st.psi);
  return o;
}

PlateOverlay default_plate(const Pose& flange) {
  PlateOverlay p;
  // Roller axis along the flange x axis, centred a radius beyond the flange.
  const Mat3& R = flange.R;
  p.roller.R.col(0) = R.col(1);
  p.roller.R.col(1) = R.col(2);
  p.roller.R.col(2) = R.col(0);
  p.roller.p = flange.p + (0.01 + p.roller_radius_m) * R.col(2);
  p.plate.R = R;
  p.plate.p = p.roller.p + (p.roller_radius_m + p.half_extents.z()) * R.col(2);
  return p;
}

// ---- Hooks ---------------------------------------------------------------

// Wired: analysis/arcs.hpp's exact arcs, every joint of configuration gc.
std::vector<ArcBand> feasible_arc_bands(const Robot& robot, const SwivelForms& forms, int gc) {
  const auto circle = elbow_circle(robot, forms, gc, 0.0);
  if (!circle) return {};
  ArcBand b;
  b.feasible = configuration_arcs(robot, forms, gc).all;
  b.zero_dir = circle->zero_dir;
  b.gc = gc;
  b.drawn_configuration = true;
  return {b};
}

// Wired: analysis/manipulability.hpp, the position ellipsoid of J_p at W.
std::optional<EllipsoidOverlay> velocity_manipulability_ellipsoid(const Robot& robot, const Joints& q) {
  const Manipulability m = manipulability(robot, q);
  EllipsoidOverlay e;
  e.centre = m.wrist;
  e.axes = m.position.axes * m.position.sigma.asDiagonal();
  if (!e.axes.allFinite()) return std::nullopt;
  return e;
}

// Wired: analysis/stiffness.hpp, the translational compliance ellipsoid.
std::optional<EllipsoidOverlay> compliance_ellipsoid(const Robot& robot, const Joints& q) {
  const ComplianceEllipsoid c = translational_compliance_ellipsoid(cartesian_stiffness(robot, q));
  EllipsoidOverlay e;
  e.centre = flange_pose(robot, q).p;
  e.axes = c.axes * c.semi_axes_m_per_n.asDiagonal();
  if (!e.axes.allFinite()) return std::nullopt;
  return e;
}

}  // namespace swivel
