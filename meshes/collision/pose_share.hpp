// What the 8 configurations of one pose share in the certified march
// (free_arcs.cpp; docs/collision.md, "What the configurations of a pose
// share").
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "analysis/redundancy/arcs.hpp"
#include "meshes/collision/collision_scene.hpp"
#include "meshes/collision/motion_bound.hpp"

namespace swivel {

// Empty at first: the answers of the pairs that move neither with ψ nor
// with the configuration, the speed bounds of each elbow, and the
// certified windows of the pairs whose relative pose two or more
// configurations share. The shoulder flip (gc bit 1) changes q1–q3
// only, keeping ⁰R₃, and the wrist flip (bit 4) q5–q7 only (ik.cpp): links 3
// and 4 move alike in the 4 configurations of one elbow, so do their pairs
// with the obstacles, the floor, the base and the flange; a link pair with
// only q1–q4 between its links moves alike in gc and gc ^ 4, one with only
// q4–q7 between them alike in gc and gc ^ 1 (shared_mask()).
struct PoseShare {
  std::array<std::optional<MotionBound>, 2> motion;          // per elbow (gc & 2): the speed bounds
  std::vector<signed char> statics;                      // per pair: −1 not known, 0 apart, 1 touching
  std::vector<std::array<std::vector<Interval>, 8>> windows;  // per pair, per gc & mask: certified free, sorted by lo
  std::vector<std::array<std::vector<Interval>, 8>> blocked;  // the same, certified in collision
};
// The configuration bits (1, 2, 4) the relative pose of parts a and b
// depends on, by body (0..8, the tool riding on 7; −1 for obstacles and the
// floor): gc & shared_mask() is the same for configurations that share it.
int shared_mask(int body_a, int body_b);
// Of windows sorted by lo, one holding ψ (lo ≤ ψ < hi), or null: the
// latest few starting at or before ψ are looked at.
const Interval* window_holding(const std::vector<Interval>& windows, double psi);
// Adds v, keeping the windows sorted by lo.
void add_window(std::vector<Interval>& windows, const Interval& v);
// The speed bounds of configuration gc: those of its elbow (motion_bound()
// depends on gc & 2 only: the flips change the joints' signs, not their
// rates, nor ⁰R₃), made once per pose into `share`.
const MotionBound& motion_of(PoseShare& share, const CollisionScene& scene, const SwivelForms& forms, int gc);

}  // namespace swivel
