#include "meshes/collision/turning.hpp"

#include "meshes/collision/triangle_distance.hpp"

#include <algorithm>
#include <cmath>

namespace swivel {

double sinusoid_window(double P, double Q, double K, bool ahead_only) {
  const double M = std::sqrt(P * P + Q * Q);  // std::hypot is ~10x slower here
  if (M <= K) return std::numeric_limits<double>::infinity();
  if (!(P < K)) return 0.0;
  const double theta = std::acos(std::clamp(K / M, -1.0, 1.0)), phi = std::atan2(Q, P);  // φ ∈ (−π, π], |φ| ≥ θ
  const double ahead = phi > 0 ? phi - theta : phi + 2 * kPi - theta;
  if (ahead_only) return std::max(0.0, ahead);
  const double behind = phi < 0 ? -phi - theta : 2 * kPi - phi - theta;
  return std::max(0.0, std::min(ahead, behind));
}

void Turning::along(const Vec3& x, const Vec3& n, double& a, double& P, double& Q) const {
  const Vec3 r = x - S, par = u * u.dot(r), perp = r - par;
  a = n.dot(S + par), P = n.dot(perp), Q = n.dot(u.cross(perp));
}

double Turning::balls(const Vec3& c, double rc, const Vec3& y, double ry, double g) const {
  const Vec3 r = c - S, w = y - S, rp = r - u * u.dot(r), wp = w - u * u.dot(w);
  const double R = rc + ry + g;
  // |x(δ) − y| > R ⇔ P cos δ + Q sin δ < (|r|² + |w|² − 2 (u·r)(u·w) − R²)/2.
  const double K = 0.5 * (r.squaredNorm() + w.squaredNorm() - 2 * u.dot(r) * u.dot(w) - R * R);
  return sinusoid_window(rp.dot(wp), u.cross(rp).dot(wp), K, ahead_only);
}

double solid_support(const CollisionShape& s, const Pose& T, const Vec3& n) {
  const Vec3 m = T.R.transpose() * n;
  double h = n.dot(T.p);
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      return h + 0.5 * (s.size.x() * std::abs(m.x()) + s.size.y() * std::abs(m.y()) + s.size.z() * std::abs(m.z()));
    case CollisionShape::Kind::Cylinder:  // a cap's centre, then its rim
      return h + 0.5 * s.length * std::abs(m.z()) + s.radius * std::sqrt(std::max(0.0, 1 - m.z() * m.z()));
    default:
      return h + s.radius;
  }
}

Vec3 nearest_on_solid(const CollisionShape& s, const Pose& T, const Vec3& x) {
  Vec3 l = T.R.transpose() * (x - T.p);
  if (s.kind == CollisionShape::Kind::Box) {
    l = l.cwiseMax(-0.5 * s.size).cwiseMin(0.5 * s.size);
  } else if (s.kind == CollisionShape::Kind::Cylinder) {
    const double rho = std::sqrt(l.x() * l.x() + l.y() * l.y());
    if (rho > s.radius) l.x() *= s.radius / rho, l.y() *= s.radius / rho;
    l.z() = std::clamp(l.z(), -0.5 * s.length, 0.5 * s.length);
  } else {
    const double n = l.norm();
    if (n > s.radius) l *= s.radius / n;
  }
  return T.R * l + T.p;
}

Vec3 separating_normal(const Triangle3& t, const CollisionShape& s, const Pose& T) {
  const Triangle3 l{T.R.transpose() * (t[0] - T.p), T.R.transpose() * (t[1] - T.p), T.R.transpose() * (t[2] - T.p)};
  Vec3 x, k;
  if (s.kind == CollisionShape::Kind::Sphere) {
    k = Vec3::Zero();
    x = closest_on_triangle(k, l);
  } else if (s.kind == CollisionShape::Kind::Cylinder) {
    const Vec3 bottom(0, 0, -0.5 * s.length), top(0, 0, 0.5 * s.length);
    k = bottom + segment_triangle(bottom, top, l).s * (top - bottom);
    x = closest_on_triangle(k, l);
  } else {
    x = (l[0] + l[1] + l[2]) / 3.0;
    for (int it = 0; it < 4; ++it) {
      k = x.cwiseMax(-0.5 * s.size).cwiseMin(0.5 * s.size);
      x = closest_on_triangle(k, l);
    }
    k = x.cwiseMax(-0.5 * s.size).cwiseMin(0.5 * s.size);
  }
  const Vec3 d = x - k;
  return d.norm() > 0 ? Vec3(T.R * d.normalized()) : Vec3::Zero();
}

}  // namespace swivel
