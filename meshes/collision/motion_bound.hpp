// How fast the arm's bodies move with ψ: for one pose and configuration, an
// upper bound on the speed of any point of body k over a window
// |ψ − ψ₀| ≤ h (docs/collision.md, "Speed bound").
//
// With the pose fixed, ⁰R₃(ψ) = R(u_sw, ψ)·⁰R₃° (seed 000 eq. (25), (53)):
// bodies 3 and 4 (between joints 3 and 5) turn rigidly about the S–W axis at
// unit rate, so a point moves at its distance from that axis. Bodies 1, 2
// turn about the fixed shoulder S, bodies 5, 6 about the fixed wrist W, at
// angular rates made of the joint rates:
//   ω₁ = q₁' z₀ = u − q₂' z₁ − q₃' z₂,   ω₂ = ω₁ + q₂' z₁ = u − q₃' z₂,
//   ω₅ = u + q₅' z₄ = −q₇' z₆ − q₆' z₅,  ω₆ = ω₅ + q₆' z₅ = −q₇' z₆,
// (body 7, the tool and the base do not move). Every joint is the angle of
// a 2-vector sinusoid p(ψ) = a sinψ + b cosψ + c built from entries of
// A sinψ + B cosψ + C (seed 000 eqs. (57)–(59), (64)–(66)), so
//   |q'| = |p × p'| / |p|² ≤ |p'| / |p|,      |q₂'| = |w'| / √(1 − w²) = |w'| / |p₁|,
// and on the window |p| ≥ |p(ψ₀)| − A h, |p'| ≤ min(A, |p'(ψ₀)| + A h)
// with A = √(|a|² + |b|²) ≥ max |p'| = max |p''|.
#pragma once

#include <array>

#include "analysis/kinematics/ik.hpp"
#include "meshes/collision/collision_scene.hpp"

namespace swivel {

// The per-pose part: sinusoid coefficients of one elbow and the bodies'
// lever arms (the largest distance of their geometry from the point or axis
// they turn about).
struct MotionBound {
  struct Sinusoid {  // p(ψ̃) = a sin ψ̃ + b cos ψ̃ + c, ψ̃ = ψ − offset
    Eigen::Vector2d a, b, c;
    double amplitude = 0;
  };
  double psi_offset = 0;
  Sinusoid p1, w2, p3, p5, w6, p7;  // w2, w6: scalar in component 0
  std::array<double, 9> lever{};    // m; bodies 0, 7, 8 unused
  // Upper bound on the speed (m/rad) of any point of body k (0..8) for every
  // ψ with |ψ − psi0| ≤ h; +inf where the bound breaks down (a singular
  // q2 = 0 or q6 = 0 inside the window).
  double speed(int body, double psi0, double h) const;
  // All bodies at once.
  std::array<double, 9> speeds(double psi0, double h) const;
  // Bounds on |q_j'| (index 1..7; [4] = 0, q4 does not move) on the window.
  std::array<double, 8> joint_rates(double psi0, double h) const;
  // The relative speed of two robot parts (0..8, the tool riding on 7): the
  // distance between them depends on the joints between them only, so
  // with chain bodies ca < cb it changes at most at
  //   Σ_{j=ca+1..cb} |q_j'| · L_j,   L_cb = distance from joint cb's axis,
  //   L_j = distance from o_{cb−1} + Σ_{k=j..cb−1} d_k   (j < cb, DH offsets d_k),
  // and at most at speed(a) + speed(b); the smaller of the two.
  double relative_speed(int a, int b, double psi0, double h) const;
  // The first of the two alone: a bound on the speed of b's points seen in
  // a's frame (tested against finite differences).
  double chain_speed(int a, int b, double psi0, double h) const;
  std::array<double, 9> axis_lever{}, joint_origin_lever{};
  std::array<double, 8> dh_d{};  // d_k, k = 1..7

  // ---- Local levers (docs/collision.md, "Local levers") -------------------
  // Bounds F_k on |ω_k| (per unit ψ) from the joint rates Q (joint_rates()),
  // so that a point of body k at lever ℓ (its distance from the axis or
  // point the body turns about: J1 axis for 1, S for 2, the S–W line for 3
  // and 4, W for 5 and 6) moves at most at F_k·ℓ; 0 for bodies 0, 7, 8.
  std::array<double, 9> factors(const std::array<double, 8>& Q) const;
  // The same for the vertical component of the velocity (the floor): with
  // ω_h the horizontal part of ω, |v_z| = |e_z·(ω_h × r)| ≤ |ω_h|·|r|;
  // ω₁ ∥ z₀ is vertical (0), ω₃ = ω₄ = u (|u_h|·distance from the S–W line).
  std::array<double, 9> floor_factors(const std::array<double, 8>& Q) const;
  double u_horizontal = 0, z6_horizontal = 0;  // |u_h|, |(z₆)_h| (joint 7's axis, fixed with the flange)
  double shoulder_wrist_m = 0;                 // |S − W|, fixed for the pose
  // Per robot part k (0..8), per sphere i of its cover: the lever arms its
  // points have — world(): for factors() as above; axis(): from the part's
  // own joint axis; s(): a bound on the distance from S valid over the
  // window (bodies 0..4: S is fixed in their frames, body 4's from q4;
  // bodies 5..8: |x − W| + |S − W|); w(): from W (bodies 5..8); j3() (body
  // 4 only, else 0): from joint 3's axis, which is fixed in frame 4 for the
  // pose (q4 is), so that a pair whose later body is 4 moves with q3 at
  // most at |q3'|·j3 — the upper arm's axis runs along link 4's side, where
  // the distance from S is ~|S − E|. The scene's constants
  // (ScenePart::axis_lever, s_lever, w_lever) are read in place; only
  // bodies 3 and 4 have levers of their own per pose (the scene must
  // outlive the bound).
  double world(int k, size_t i) const {
    switch (k) {
      case 1: return axis(1, i);  // about the J1 axis
      case 2: return s(2, i);     // about S
      case 3: return world3[i];   // about the S–W line
      case 4: return world4[i];
      case 5:
      case 6: return w(k, i);  // about W
      default: return 0.0;     // 0, 7, 8 do not move
    }
  }
  double axis(int k, size_t i) const { return at(scene->parts[k].axis_lever, i); }
  double s(int k, size_t i) const { return k == 4 ? s4[i] : k >= 5 ? w(k, i) + shoulder_wrist_m : at(scene->parts[k].s_lever, i); }
  double w(int k, size_t i) const { return at(scene->parts[k].w_lever, i); }
  double j3(int k, size_t i) const { return k == 4 ? j3_4[i] : 0.0; }
  const CollisionScene* scene = nullptr;
  std::vector<double> world3, world4, s4, j3_4;  // per sphere of bodies 3 and 4
  static double at(const std::vector<double>& v, size_t i) { return i < v.size() ? v[i] : 0.0; }  // body 0: none computed (it never moves)
};

MotionBound motion_bound(const CollisionScene& scene, const SwivelForms& forms, int gc);

}  // namespace swivel
