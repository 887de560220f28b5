#include "meshes/collision/motion_bound.hpp"

#include <cmath>
#include <limits>

#include "analysis/kinematics/kinematics.hpp"

namespace swivel {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

MotionBound::Sinusoid entries(const SwivelForms::Elbow& el, bool wrist, int r0, int c0, int r1, int c1) {
  const Mat3& A = wrist ? el.Aw : el.As;
  const Mat3& B = wrist ? el.Bw : el.Bs;
  const Mat3& C = wrist ? el.Cw : el.Cs;
  MotionBound::Sinusoid s;
  s.a = {A(r0, c0), r1 < 0 ? 0.0 : A(r1, c1)};
  s.b = {B(r0, c0), r1 < 0 ? 0.0 : B(r1, c1)};
  s.c = {C(r0, c0), r1 < 0 ? 0.0 : C(r1, c1)};
  s.amplitude = std::sqrt(s.a.squaredNorm() + s.b.squaredNorm());
  return s;
}

struct Value {
  double lo_norm, hi_rate;  // lower bound of |p|, upper bound of |p'| on the window
};

Value window(const MotionBound::Sinusoid& s, double sn, double cs, double h) {
  const Eigen::Vector2d p = s.a * sn + s.b * cs + s.c;
  const Eigen::Vector2d dp = s.a * cs - s.b * sn;
  // A little slack for rounding (the coefficients are O(1)).
  const double slack = 1e-12;
  return {p.norm() - s.amplitude * h - slack, std::min(s.amplitude, dp.norm() + s.amplitude * h) + slack};
}

double rate(double numerator, double denominator) { return denominator > 0 ? numerator / denominator : kInf; }

// Largest distance of the body's geometry from the line through `o` along
// the unit `u` (u = 0: from the point o), in body coordinates.
double lever_arm(const CollisionBody& b, const Vec3& o, const Vec3& u) {
  double best = 0;
  for (const CollisionShape& s : b.shapes) {
    double r;
    for (const Vec3& x : hull_points(s, r)) {
      Vec3 d = x - o;
      d -= u * u.dot(d);
      best = std::max(best, d.norm() + r);
    }
  }
  return best;
}

}  // namespace

MotionBound motion_bound(const CollisionScene& scene, const SwivelForms& forms, int gc) {
  const SwivelForms::Elbow& el = forms.for_gc(gc);
  MotionBound m;
  m.psi_offset = el.psi_offset;
  // Shoulder: M = [R03.col0, −R03.col2, R03.col1] = Rz(q1)Ry(q2)Rz(q3):
  // q1 = atan2(M12, M02), cos q2 = M22, q3 from (M20, M21) ~ (R03(2,0), R03(2,2)).
  m.p1 = entries(el, false, 0, 1, 1, 1);
  m.w2 = entries(el, false, 2, 1, -1, 0);
  m.p3 = entries(el, false, 2, 0, 2, 2);
  // Wrist: ⁴R₇ = Rz(q5)Ry(q6)Rz(q7).
  m.p5 = entries(el, true, 0, 2, 1, 2);
  m.w6 = entries(el, true, 2, 2, -1, 0);
  m.p7 = entries(el, true, 2, 0, 2, 1);

  // Lever arms: robot constants from the scene, except bodies 3 and 4
  // (their distance from the S–W line, fixed in their frames for a pose).
  const Robot& robot = scene.robot;
  m.lever = scene.centre_lever;
  m.lever[1] = scene.axis_lever[1];  // ω₁ ∥ z₀: the distance from the J1 axis
  m.lever[0] = m.lever[7] = m.lever[8] = 0;
  const Joints q = joints_at(robot, forms, 0.0, gc).q;
  const ArmFrames a = fk(robot, q);
  for (int k : {3, 4}) {
    const Pose& F = a.frames[k];
    m.lever[k] = lever_arm(scene.model.bodies[k], F.R.transpose() * (forms.shoulder - F.p), F.R.transpose() * forms.u_sw);
  }
  m.axis_lever = scene.axis_lever;
  m.joint_origin_lever = scene.joint_origin_lever;
  m.dh_d = {0, robot.d_bs_m, 0, robot.d_se_m, 0, robot.d_ew_m, 0, robot.d_wf_m};

  // Local levers per sphere of each part's cover.
  m.u_horizontal = std::hypot(forms.u_sw.x(), forms.u_sw.y());
  m.z6_horizontal = std::hypot(a.frames[6].R(0, 2), a.frames[6].R(1, 2));
  m.shoulder_wrist_m = (forms.wrist - forms.shoulder).norm();
  m.scene = &scene;
  for (int k : {3, 4}) {
    const ScenePart& part = scene.parts[k];
    const Pose& F = a.frames[k];
    const Vec3 S = F.R.transpose() * (forms.shoulder - F.p), u = F.R.transpose() * forms.u_sw;
    const Vec3 z3 = F.R.transpose() * a.frames[3].R.col(2);  // joint 3's axis (through S), fixed in frame 4 for the pose
    std::vector<double>& world = k == 3 ? m.world3 : m.world4;
    for (const CoverNode& node : part.cover) {
      const CoverSphere& sp = node.sphere;
      Vec3 d = sp.centre - S;
      d -= u * u.dot(d);
      world.push_back(d.norm() + sp.radius);  // about the S–W line
      if (k != 4) continue;
      m.s4.push_back((sp.centre - S).norm() + sp.radius);  // q4 is fixed for the pose: so is S in frame 4
      Vec3 e = sp.centre - S;
      e -= z3 * z3.dot(e);
      m.j3_4.push_back(e.norm() + sp.radius);
    }
  }
  return m;
}

std::array<double, 8> MotionBound::joint_rates(double psi0, double h) const {
  const double t = psi0 - psi_offset, sn = std::sin(t), cs = std::cos(t);
  const Value v1 = window(p1, sn, cs, h), v3 = window(p3, sn, cs, h), v5 = window(p5, sn, cs, h), v7 = window(p7, sn, cs, h);
  const Value vw2 = window(w2, sn, cs, h), vw6 = window(w6, sn, cs, h);
  // |p1| = |p3| = sin|q2|, |p5| = |p7| = sin|q6| (unit rows / columns); the
  // larger of the two lower bounds holds for both.
  const double s2 = std::max(v1.lo_norm, v3.lo_norm), s6 = std::max(v5.lo_norm, v7.lo_norm);
  return {0.0, rate(v1.hi_rate, s2), rate(vw2.hi_rate, s2), rate(v3.hi_rate, s2), 0.0,
          rate(v5.hi_rate, s6), rate(vw6.hi_rate, s6), rate(v7.hi_rate, s6)};
}

double MotionBound::chain_speed(int a, int b, double psi0, double h) const {
  int ca = a == 8 ? 7 : a, cb = b == 8 ? 7 : b;
  if (ca > cb) std::swap(ca, cb), std::swap(a, b);
  if (ca == cb) return 0.0;  // one rigid body
  const std::array<double, 8> Q = joint_rates(psi0, h);
  double rel = 0, offset = 0;
  for (int j = cb; j > ca; --j) {
    if (j < cb) offset += dh_d[j];  // |o_{cb−1} − o_{j−1}| ≤ Σ_{k=j..cb−1} d_k
    if (Q[j] == 0) continue;
    rel += Q[j] * (j == cb ? axis_lever[b] : joint_origin_lever[b] + offset);
  }
  return rel;
}

double MotionBound::relative_speed(int a, int b, double psi0, double h) const {
  const std::array<double, 9> v = speeds(psi0, h);
  return std::min(v[a] + v[b], chain_speed(a, b, psi0, h));
}

std::array<double, 9> MotionBound::speeds(double psi0, double h) const {
  const std::array<double, 8> q = joint_rates(psi0, h);
  const double Q1 = q[1], Q2 = q[2], Q3 = q[3], Q5 = q[5], Q6 = q[6], Q7 = q[7];
  std::array<double, 9> v{};
  v[1] = std::min(Q1, 1 + Q2 + Q3) * lever[1];  // ω₁ ∥ z₀: speed = |ω₁| · distance to the J1 axis
  v[2] = std::min(Q1 + Q2, 1 + Q3) * lever[2];
  v[3] = lever[3];
  v[4] = lever[4];
  v[5] = std::min(1 + Q5, Q6 + Q7) * lever[5];
  v[6] = std::min(1 + Q5 + Q6, Q7) * lever[6];
  for (int k = 0; k < 9; ++k)
    if (lever[k] == 0) v[k] = 0;  // no geometry (or not moving): nothing to bound
  return v;
}

std::array<double, 9> MotionBound::factors(const std::array<double, 8>& q) const {
  std::array<double, 9> f{};
  f[1] = std::min(q[1], 1 + q[2] + q[3]);
  f[2] = std::min(q[1] + q[2], 1 + q[3]);
  f[3] = f[4] = 1;
  f[5] = std::min(1 + q[5], q[6] + q[7]);
  f[6] = std::min(1 + q[5] + q[6], q[7]);
  return f;
}

std::array<double, 9> MotionBound::floor_factors(const std::array<double, 8>& q) const {
  // Horizontal parts: ω₁ = q₁'z₀ (vertical); ω₂ = q₁'z₀ + q₂'z₁ = u − q₃'z₂;
  // ω₃ = ω₄ = u; ω₅ = u + q₅'z₄ = −q₇'z₆ − q₆'z₅; ω₆ = u + q₅'z₄ + q₆'z₅ = −q₇'z₆.
  const double uh = u_horizontal, zh = z6_horizontal;
  std::array<double, 9> f{};
  f[2] = std::min(q[2], uh + q[3]);
  f[3] = f[4] = uh;
  f[5] = std::min(uh + q[5], q[6] + zh * q[7]);
  f[6] = std::min(uh + q[5] + q[6], zh * q[7]);
  return f;
}

double MotionBound::speed(int body, double psi0, double h) const { return speeds(psi0, h)[body]; }

}  // namespace swivel
