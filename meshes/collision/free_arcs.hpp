// Certified collision-free swivel arcs (issue 15; docs/collision.md): per
// configuration, the joint-limit arcs (analysis/redundancy/arcs.hpp) intersected with
// the ψ where no checked pair of the scene is within padding.
//
// Guarantee: every ψ reported free is collision-free — each free interval is
// a union of windows, per pair, |ψ − ψ₀| ≤ r where a lower bound d of the
// distance at ψ₀ and the speed bound V (motion_bound.hpp) give r·V(r) ≤ d −
// padding − ε, or [ψ₀, ψ₀ + r] where the closed-form motion of links 3 and 4
// keeps them apart (turning.hpp); a window may come from another
// configuration that moves the pair alike (PoseShare). Every boundary is
// located to `tolerance_rad` (a reported boundary lies at most that far
// inside the blocked side's true extent).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/redundancy/arcs.hpp"
#include "meshes/collision/clearance.hpp"
#include "meshes/collision/pose_share.hpp"

namespace swivel {

struct BlockedArc {
  Interval psi;
  // The pair found colliding first inside the arc (names), and every pair
  // found colliding there. An arc too narrow to certify without a pair
  // found in contact (a graze, or a singular q2 = 0 / q6 = 0 crossing)
  // names the closest pair and has `grazing` set.
  std::string a, b;
  std::vector<std::pair<std::string, std::string>> pairs;
  bool grazing = false;
};

struct CollisionArcs {
  IntervalSet limits;                 // the joint-limit arcs
  IntervalSet free;                   // limits and no collision
  std::vector<BlockedArc> collisions;  // limits minus free, with the pairs
};

struct FreeArcs {
  Reach reach = Reach::Ok;
  std::array<CollisionArcs, 8> gc;
  IntervalSet union_free;
  size_t distance_queries = 0;  // FCL distance / collision calls, all configurations
  size_t bound_queries = 0;     // certificates from the sphere covers (or the floor's support points) alone, no FCL
};

struct FreeArcOptions {
  double tolerance_rad = 1e-4;          // boundary accuracy
  double blocked_step_rad = 0.5 * kPi / 180;  // step inside blocked arcs (narrower free gaps may be missed)
  // FCL's relative error for the distance lower bounds (clearance.hpp): far
  // pairs need no exact distance; near a contact (lower bound below
  // exact_below_m) the exact distance is taken.
  double rel_err = 1.0;
  double exact_below_m = 0.01;
  // Subtracted from every distance: FCL's GJK (distances and the reference
  // collision test, both to 1e-9 m) and rounding.
  double distance_slack_m = 1e-8;
  // The same where both our distance and FCL's collision test are in
  // closed form (meshes against spheres).
  double exact_slack_m = 1e-9;
  // A certificate from the sphere covers alone is taken when its radius is
  // at least this share of the largest one an exact distance could give.
  double cheap_ratio = 0.2;
  std::string joints = "all";           // which joint-limit arcs (analysis/redundancy/arcs.hpp select())
};

CollisionArcs configuration_free_arcs(const CollisionScene& scene, const SwivelForms& forms, const IntervalSet& limits, int gc,
                                      const FreeArcOptions& options = {}, size_t* queries = nullptr, size_t* bound_queries = nullptr);
// The same sharing `share` with other calls for the same pose.
CollisionArcs configuration_free_arcs(const CollisionScene& scene, const SwivelForms& forms, const IntervalSet& limits, int gc,
                                      const FreeArcOptions& options, PoseShare& share, size_t* queries = nullptr,
                                      size_t* bound_queries = nullptr);
FreeArcs free_arcs(const CollisionScene& scene, const SwivelForms& forms, const FeasibleArcs& limits,
                   const FreeArcOptions& options = {});

}  // namespace swivel
