#include "analysis/manipulability.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "analysis/kinematics.hpp"
#include "analysis/symmetric_eigen.hpp"

namespace swivel {
namespace {

// The ellipsoid of A = J Jᵀ from its eigenvalues λ (descending) and unit
// eigenvectors V (columns; symmetric_eigen's sign: the largest-magnitude
// component positive) — seed 001 eqs. (3.15)–(3.22).
template <int N>
ManipEllipsoid<N> ellipsoid_of(const Eigen::Matrix<double, N, 1>& lambda, const Eigen::Matrix<double, N, N>& V) {
  ManipEllipsoid<N> e;
  const double lambda_max = std::max(0.0, lambda[0]);
  // Eigenvalues of J Jᵀ carry absolute errors ~ ε·λ_max: below 8ε·λ_max the
  // rank is lost to working precision.
  const double zero = 8.0 * std::numeric_limits<double>::epsilon() * lambda_max;
  e.yoshikawa = 1.0;
  for (int i = 0; i < N; ++i) {
    const double l = lambda[i];
    e.sigma[i] = l > zero ? std::sqrt(l) : 0.0;
    e.force[i] = e.sigma[i] > 0 ? 1.0 / e.sigma[i] : std::numeric_limits<double>::infinity();
    e.yoshikawa *= e.sigma[i];
  }
  e.axes = V;
  if constexpr (N == 3) e.axes.col(2) = e.axes.col(0).cross(e.axes.col(1)).array() + 0.0;
  e.inverse_condition = e.sigma[0] > 0 ? e.sigma[N - 1] / e.sigma[0] : 0.0;
  return e;
}

// 6×6: cyclic Jacobi, parallel ordering (analysis/symmetric_eigen.hpp),
// ~1.8× faster here than Householder + implicit QR (docs/performance.md).
// + 0.0 writes −0 as +0 (for printing).
ManipEllipsoid<6> ellipsoid_of(const Eigen::Matrix<double, 6, 6>& A) {
  const SymmetricEigen<6> es = symmetric_eigen(A);  // reads ½(A + Aᵀ)
  Eigen::Matrix<double, 6, 6> V = es.vectors.array() + 0.0;
  return ellipsoid_of<6>(es.values, V);
}

// 3×3: Eigen's closed-form (trigonometric) solver, ~3× faster than its QR
// iteration, residual ‖A V − V Λ‖ ~ 1e-15·‖A‖ in the tests; ascending, so
// read backwards, and signed here: the largest-magnitude component (the
// first of equal ones) positive, −0 written as +0 (for printing).
ManipEllipsoid<3> ellipsoid_of(const Mat3& A) {
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(0.5 * (A + A.transpose()));
  Mat3 V = es.eigenvectors().rowwise().reverse();
  for (int i = 0; i < 3; ++i) {
    int k = 0;
    V.col(i).cwiseAbs().maxCoeff(&k);
    if (V(k, i) < 0) V.col(i) = -V.col(i);
    V.col(i) = V.col(i).array() + 0.0;
  }
  return ellipsoid_of<3>(es.eigenvalues().reverse(), V);
}

// The wrist centre W = p_7 − d_wf·z_6 read off J, without a second pass of
// FK (~90 ns, a sixth of manipulability_figures). p_7 from J's first two
// columns (seed 000 eqs. (75)–(78), J_i = [z_{i−1} × (p_7 − o_{i−1}); z_{i−1}]):
// column 1 has z_0 = e_z, o_0 = 0, so J_v1 = (−p_y, p_x, 0); column 2 has
// o_1 = S = (0, 0, d_bs) and z_1 ⊥ e_z (α_1 = −90°), so with u = p_7 − S,
// J_v2 = (z_1y·u_z, −z_1x·u_z, ·) and u_z = z_1y·J_v2,x − z_1x·J_v2,y
// (z_1x² + z_1y² = 1). Agrees with fk(...).wrist to rounding (≤ 1e-14 m
// in tests/test_manipulability.cpp).
Vec3 wrist_from_jacobian(const Jacobian& J, const Robot& robot) {
  const double z1x = J(3, 1), z1y = J(4, 1);
  const Vec3 p7(J(1, 0), -J(0, 0), robot.d_bs_m + z1y * J(0, 1) - z1x * J(1, 1));
  return p7 - robot.d_wf_m * J.block<3, 1>(3, 6);  // seed 000 eq. (31)
}

}  // namespace

PositionJacobian position_jacobian(const Jacobian& J, double d_wf_m) {
  const Vec3 z6 = J.block<3, 1>(3, 6);
  PositionJacobian Jp;
  for (int i = 0; i < 4; ++i) {
    const Vec3 zi = J.block<3, 1>(3, i);
    Jp.col(i) = J.block<3, 1>(0, i) - d_wf_m * zi.cross(z6);  // seed 001 eq. (3.10)
  }
  return Jp;
}

Mat3 orientation_jacobian(const Jacobian& J) { return J.block<3, 3>(3, 4); }  // seed 001 eq. (3.12), ω rows

ManipEllipsoid<6> manipulability_ellipsoid(const Jacobian& J) {
  return ellipsoid_of(Eigen::Matrix<double, 6, 6>(J * J.transpose()));  // seed 001 eqs. (3.7)–(3.8)
}
ManipEllipsoid<3> manipulability_ellipsoid(const PositionJacobian& Jp) {
  return ellipsoid_of(Mat3(Jp * Jp.transpose()));  // seed 001 eqs. (3.9), (3.15)
}
ManipEllipsoid<3> manipulability_ellipsoid(const Mat3& Jo) {
  return ellipsoid_of(Mat3(Jo * Jo.transpose()));  // seed 001 eq. (3.11)
}

Manipulability manipulability(const Jacobian& J, double d_wf_m, const Vec3& wrist) {
  Manipulability m;
  m.whole = manipulability_ellipsoid(J);
  m.position = manipulability_ellipsoid(position_jacobian(J, d_wf_m));
  m.orientation = manipulability_ellipsoid(orientation_jacobian(J));
  m.wrist = wrist;
  return m;
}

Manipulability manipulability(const Robot& robot, const Joints& q) {
  const Jacobian J = jacobian(robot, q);
  return manipulability(J, robot.d_wf_m, wrist_from_jacobian(J, robot));
}

ManipulabilityFigures manipulability_figures(const Robot& robot, const Joints& q, const Vec3& p_m) {
  const Jacobian J = jacobian(robot, q);
  ManipulabilityFigures out;
  out.wrist = wrist_from_jacobian(J, robot);
  const Eigen::Matrix<double, 6, 6> A = J * J.transpose();
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(A);
  if (llt.info() == Eigen::Success) out.yoshikawa = llt.matrixLLT().diagonal().prod();  // √det = Π L_ii
  const ManipEllipsoid<3> pos = manipulability_ellipsoid(position_jacobian(J, robot.d_wf_m));
  out.position_sigma_max = pos.sigma[0];
  const Vec3 d = p_m - out.wrist;
  if (!(d.norm() > 0)) throw std::invalid_argument("the next point P_M coincides with the wrist centre");
  out.M = ellipsoid_radius(pos, d);
  return out;
}

double ellipsoid_radius(const ManipEllipsoid<3>& e, const Vec3& d) {
  const double n = d.norm();
  if (!(std::isfinite(n) && n > 0)) throw std::invalid_argument("direction must be a finite non-zero vector");
  const Vec3 dh = d / n;
  // d̂ᵀ (J Jᵀ)⁻¹ d̂ in the eigenbasis: Σ (u_i·d̂)² / σ_i².
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    const double c = e.axes.col(i).dot(dh);
    if (e.sigma[i] > 0)
      s += c * c / (e.sigma[i] * e.sigma[i]);
    else if (std::abs(c) > 1e-12)
      return 0.0;  // d̂ leaves the flat ellipsoid at once
  }
  return s > 0 ? 1.0 / std::sqrt(s) : 0.0;
}

double capacity_toward(const Manipulability& m, const Vec3& p_m) {
  const Vec3 d = p_m - m.wrist;
  if (!(d.norm() > 0)) throw std::invalid_argument("the next point P_M coincides with the wrist centre");
  return ellipsoid_radius(m.position, d);
}

}  // namespace swivel
