// Distances between the parts of a collision scene at one joint vector, and
// the clearance: the smallest distance over the checked pairs (issue 15).
// Distances are FCL 0.7's (exact for meshes: OBBRSS trees, triangle
// distances; GJK for primitives, to 1e-7 m); the floor's is exact from
// the shapes' support points (a mesh's lowest point is a vertex).
#pragma once

#include <array>
#include <limits>

#include "meshes/collision/collision_scene.hpp"

namespace swivel {

// World poses of the robot's bodies 0..8 (frame of body k → base).
struct PartPoses {
  std::array<Pose, 9> body;
};
PartPoses part_poses(const CollisionScene& scene, const Joints& q);

// Distance of a pair at those poses; ≤ 0 when they touch or overlap.
// When `enough` is given, a cheaper lower bound (bounding spheres) may be
// returned instead, as long as it is ≥ `enough`.
//
// `rel_err` > 0 lets FCL's tree traversal stop early: it then returns D with
// true distance ≥ D / (1 + rel_err) (FCL prunes a pair of bounding volumes
// with lower bound c when c·(1 + rel_err) ≥ D; abs_err is set to +inf so
// that this is the only test), and pair_distance returns that lower bound.
double pair_distance(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses,
                     double enough = std::numeric_limits<double>::infinity(), double rel_err = 0.0);
// The same by FCL alone (no cover), for meshes against cylinders and
// spheres too: the reference the tests compare pair_distance with.
double fcl_pair_distance(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses);
// FCL's collision test of a pair (the floor as a 100 m FCL box below floor_z): the
// sampling reference, independent of pair_distance. Its GJK/EPA run to
// `gjk_tolerance`: FCL's own default, 1e-6 m, calls a mesh and a cylinder
// in contact up to ~1e-6 m apart (seen at 2.3e-7 and 7.3e-7 m by FCL's
// distance and ours), which blurs the boundary of a slow, nearly
// tangential approach by up to 3e-4 rad (docs/reliability.md).
constexpr double kReferenceGjkTolerance = 1e-9;
constexpr double kFclDefaultGjkTolerance = 1e-6;  // what a sampling planner runs with (the benchmark's peer)
bool pair_collides(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses,
                   double gjk_tolerance = kReferenceGjkTolerance);

// For a mesh part against a cylinder or sphere obstacle: how deep the
// deepest vertex of the part lies inside the solid (its distance to the
// solid's boundary; 0 when none is inside or the pair is of another kind).
// A rigid motion that moves every point less than that keeps the pair in
// collision.
double penetration_depth(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses);
// The distance from a triangle (in the shape's own frame) to a solid box,
// cylinder or sphere; ≤ 0 when they intersect. In closed form for spheres,
// boxes and cylinders whose nearest point is on the side
// (triangle_distance.hpp), else FCL's GJK to 1e-9 m (a cylinder's cap).
double triangle_solid_distance(const Triangle3& t, const CollisionShape& solid);
// True when pair_distance of this pair is exact whatever rel_err (a mesh
// part against a cylinder or sphere obstacle: the closed-form branch and bound).
bool distance_is_exact(const CollisionScene& scene, const CheckedPair& pair);
// The exact test "closer than gap" (≥ 0) of one pair, cheap where it can
// be: a mesh part against a cylinder or sphere obstacle by the sphere cover
// and closed-form triangle distances (triangle_distance.hpp), stopping at
// the first triangle within gap; otherwise FCL's collision test for gap 0;
// for gap > 0 two mesh parts of the arm by their sphere trees and
// closed-form triangle tests (stopping at the first triangle pair within
// gap), the rest by FCL's cheap lower bound (rel_err = 1) first and the
// exact distance only when that does not already settle it. The tests hold
// it to FCL's answer.
bool pair_within(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double gap);
// pair_within(gap = the environment's padding): "in collision".
bool pair_touches(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses);

struct Clearance {
  double distance_m = std::numeric_limits<double>::infinity();  // +inf when nothing is checked
  int pair = -1;  // index into scene.pairs of the closest pair
};
Clearance clearance(const CollisionScene& scene, const Joints& q);

// Some checked pair closer than padding: what a sampling planner checks per
// sample. `pair`, if given, receives the first colliding pair's index.
// Exact, and cheap where it can be: a pair whose sphere covers
// (sphere_cover.hpp) stay apart — every pair of leaves farther than padding
// after pruning the trees — cannot touch; the others get FCL's collision
// test (distances when padding > 0). The pair that collided last is tried
// first (`hint`, optional, in and out).
bool in_collision(const CollisionScene& scene, const Joints& q, int* pair = nullptr, int* hint = nullptr);
// The same answer from FCL alone (collide() of every checked pair, the
// floor a 100 m box; distances when padding > 0): the reference the tests
// and the benchmark sample with, independent of the covers and of
// pair_distance.
bool fcl_in_collision(const CollisionScene& scene, const Joints& q, int* pair = nullptr,
                      double gjk_tolerance = kReferenceGjkTolerance);
// True when the sphere covers prove pair `pair` farther apart than `gap`.
bool covers_apart(const CollisionScene& scene, const CheckedPair& pair, const PartPoses& poses, double gap);

}  // namespace swivel
