// Links 3 and 4 turn rigidly about the shoulder–wrist line at unit rate:
// with the pose fixed, ⁰R₃(ψ₀ + δ) = R(u, δ)·⁰R₃(ψ₀) (seed 000 eq. (25)),
// and frames 3 and 4 keep their distance from S. A point x of theirs moves as
//   x(δ) = S + x∥ + cos δ·x⊥ + sin δ·(u × x⊥),   x − S = x∥ + x⊥, x∥ ∥ u,
// so against anything that does not move with ψ (the obstacles, the floor,
// links 0 and 7, the tool) the quantities a certificate needs are
// sinusoids of δ, and the window where they keep their sign is in closed
// form — no speed bound (docs/collision.md, "Links 3 and 4"):
//  - two balls, one turning: |x(δ) − y|² = |x − S|² + |y − S|² − 2(x∥·(y − S) + P cos δ + Q sin δ);
//  - a turning point above a fixed plane n·y = h: n·x(δ) = a + P cos δ + Q sin δ.
#pragma once

#include <algorithm>
#include <limits>

#include "analysis/core/types.hpp"
#include "meshes/collision/collision_model.hpp"
#include "meshes/collision/sphere_cover.hpp"

namespace swivel {

// The half-width of the window around δ = 0 where P cos δ + Q sin δ < K,
// given that it holds at δ = 0: P cos δ + Q sin δ = M cos(δ − φ) fails on
// |δ − φ| < θ (mod 2π), θ = acos(K/M); +∞ when M ≤ K (it never fails); 0
// when it fails at δ = 0. `ahead_only`: the w with the inequality holding
// on 0 ≤ δ ≤ w instead (the first failure ahead; behind is not looked at).
double sinusoid_window(double P, double Q, double K, bool ahead_only = false);

struct Turning {
  Vec3 S, u;  // a point of the line and its unit direction (world)
  // The windows below hold on |δ| ≤ w, or on 0 ≤ δ ≤ w when ahead_only
  // (the march moves up: leaving a contact, the window ahead is wide while
  // the one behind is not).
  bool ahead_only = false;
  // n·x(δ) = a + P cos δ + Q sin δ for the point x (at δ = 0).
  void along(const Vec3& x, const Vec3& n, double& a, double& P, double& Q) const;
  // The window where the ball (c, rc), turning, and the fixed ball (y, ry)
  // stay more than g apart.
  double balls(const Vec3& c, double rc, const Vec3& y, double ry, double g) const;
  // The window where every ball (x, radius) of the turning points xs stays
  // above the plane n·y = h + g (n a unit vector).
  template <class Points>
  double above(const Points& xs, double radius, const Vec3& n, double h, double g) const {
    double w = std::numeric_limits<double>::infinity();
    for (const Vec3& x : xs) {
      double a, P, Q;
      along(x, n, a, P, Q);
      w = std::min(w, sinusoid_window(-P, -Q, a - radius - h - g, ahead_only));  // n·x(δ) − radius > h + g
    }
    return w;
  }
};

// A unit normal n of a plane between the triangle t (world) and the solid
// (nearly the direction from the solid's nearest point to the triangle's):
// exact for spheres, the capsule's nearest pair for cylinders, a few
// alternating projections for boxes. Any unit n gives a valid plane
// n·y = solid_support(n); the nearer n is to the witness direction, the
// wider the window. Zero when they touch.
Vec3 separating_normal(const Triangle3& t, const CollisionShape& s, const Pose& T);

// A solid box, cylinder or sphere `s` posed by `T` (its frame → world):
// its support along the unit n (max n·y over the solid: a plane n·y = h
// with the whole solid on one side), and its point nearest to x.
double solid_support(const CollisionShape& s, const Pose& T, const Vec3& n);
Vec3 nearest_on_solid(const CollisionShape& s, const Pose& T, const Vec3& x);

}  // namespace swivel
