// The collision environment in a picture (issue 15; docs/collision.md): the
// table and the obstacles as meshes, the swivel angles that are within the
// joint limits but collide, and which obstacles the drawn arm touches. The
// one place where the collision library's results become overlay data
// (render/scene/overlay_data.hpp); the scene builder draws them when
// OverlaySet::environment and OverlaySet::arcs / path_arcs ask.
#pragma once

#include <string>
#include <vector>

#include "meshes/collision/free_arcs.hpp"
#include "render/scene/overlay_data.hpp"

namespace swivel {

// Every obstacle of `env` as a mesh in its own frame (box: its 12 faces;
// cylinder: about local z, centred; sphere; mesh: as read, scaled), and
// the floor height.
EnvironmentOverlay environment_overlay(const Environment& env);

// The obstacles (and "floor") that collide with the arm at q: FCL's
// collision test of every checked pair with an environment part, or the
// distance ≤ padding when the environment has one (meshes/collision/
// clearance.hpp, as in_collision()). Self-collisions name no obstacle.
std::vector<std::string> colliding_obstacles(const CollisionScene& scene, const Joints& q);

// Sets band.collided for every band: its joint-limit arcs minus the
// certified collision-free arcs of its configuration (configuration_free_arcs:
// every free ψ is collision-free, boundaries to 1e-4 rad). Returns the
// blocked arcs with the pairs that block them, band by band.
std::vector<std::vector<BlockedArc>> mark_arc_collisions(std::vector<ArcBand>& bands, const CollisionScene& scene,
                                                         const SwivelForms& forms);

// The same for the circles along a path: circle k's collided ψ from the
// flange pose poses[circle.point] (forms in `ref`, the study's reference,
// as circle.feasible) and its configuration.
void mark_path_collisions(PathArcsOverlay& arcs, const CollisionScene& scene, const std::vector<Pose>& poses,
                          PsiReference ref);

// limits minus free: the ψ a CollisionArcs blocks.
IntervalSet collided_psi(const CollisionArcs& arcs);

}  // namespace swivel
