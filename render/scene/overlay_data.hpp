// What the analysis tells the picture: plain data, filled from fk/ik here
// where that is all it takes, and by the hooks below for the results of the
// per-pose analysis (feasible arcs, manipulability and compliance
// ellipsoids) and of path studies. The scene builder draws whatever is set.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/kinematics/ik.hpp"
#include "analysis/redundancy/intervals.hpp"
#include "analysis/kinematics/kinematics.hpp"
#include "analysis/redundancy/elbow_circle.hpp"
#include "meshes/mesh.hpp"

namespace swivel {

struct ProfileResults;  // analysis/studies/study_results.hpp
struct Study;           // analysis/studies/study.hpp

// Feasible swivel angles of one configuration, drawn on (or next to) the
// elbow circle: green where feasible, red where not.
struct ArcBand {
  IntervalSet feasible;           // ψ in [-π, π] (analysis/redundancy/intervals.hpp)
  Vec3 zero_dir = Vec3::UnitX();  // ψ = 0 of this configuration (its elbow sign's reference arm)
  int gc = 0;
  bool drawn_configuration = true;  // on the circle; others ride on rings just outside it
  // ψ within the joint limits but in collision with the environment or the
  // arm itself (a subset of `feasible`; render/scene/environment_overlay.hpp):
  // drawn in the collision colour instead of green. Empty without an environment.
  IntervalSet collided;
};

// An ellipsoid {centre + axes·u : |u| = 1}; columns of `axes` are the
// semi-axes in the quantity's own units (m/s per rad/s, m/N, …); the scene
// builder scales them to metres for display (SceneOptions).
struct EllipsoidOverlay {
  Vec3 centre = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
};

struct PathOverlay {
  std::vector<Vec3> points;       // the tool path, in order
  std::vector<Pose> targets;      // frames drawn along it (may be fewer than points)
};

// Seed 000's thin-wall support (§5): a roller on the tool pressing a thin
// plate. The plate's z axis is its normal.
struct PlateOverlay {
  Pose plate;                     // centre of the plate
  Vec3 half_extents{0.16, 0.12, 0.003};
  Pose roller;                    // centre of the roller, z = its axis
  double roller_radius_m = 0.03, roller_length_m = 0.04;
};

// Feasible swivel arcs along a study's path (seed 001 §4.5, fig. 4.11: the
// elbow positions the arm can take at each path point, in blue on the
// black circles; fig. 4.19: the chosen sequence in red). At a few path
// points the elbow circle of that flange pose, its ψ feasible for the
// configuration the plan uses there, and through the circles the elbow's
// curves: the plan, the pointwise optimum and the best constant ψ.
struct PathCircle {
  int point = 0;         // path index
  int gc = 0;            // the configuration whose arcs are drawn (the plan's there)
  ElbowCircle circle;    // zero_dir: ψ = 0 of gc; psi: the plan's ψ (or the optimum's without a plan)
  bool planned = false;  // circle.psi is the plan's
  // ψ with every joint within its limits, with joints 1–4 (the arm group),
  // with joints 5–7 (the wrist group): seed 001 figs. 3.7–3.9.
  IntervalSet feasible, arm, wrist;
  // ψ of `feasible` where the arm collides (environment_overlay.hpp:
  // mark_path_collisions); empty without an environment.
  IntervalSet collided;
};

struct PathArcsOverlay {
  std::vector<PathCircle> circles;
  // The elbow E(s) through the path points, as polylines broken where the
  // curve leaves the arcs or changes configuration.
  std::vector<std::vector<Vec3>> plan, optimum, constant;
};

// The robot's surroundings of a collision environment (meshes/collision/
// environment.hpp): the table under the robot (the half-space z ≤ floor_z_m,
// drawn as a slab under what the picture shows) and every obstacle as a
// mesh in its own frame.
struct EnvironmentOverlay {
  struct Solid {
    std::string name;
    MeshPtr mesh;  // in the obstacle's frame
    Pose pose;     // obstacle frame → base frame
  };
  std::optional<double> floor_z_m;
  std::vector<Solid> obstacles;
  // Obstacles (or "floor") in collision with the arm at the drawn q: drawn
  // in the collision colour.
  std::vector<std::string> colliding;
};

struct OverlayData {
  std::optional<ElbowCircle> elbow_circle;  // absent when the arm is stretched (radius 0)
  Vec3 shoulder = Vec3::Zero(), elbow = Vec3::Zero(), wrist = Vec3::Zero();
  Pose flange;
  std::vector<ArcBand> arcs;
  std::optional<EllipsoidOverlay> manipulability;  // velocity manipulability (at the wrist or flange)
  std::optional<EllipsoidOverlay> compliance;      // translational compliance at the flange
  std::optional<PathOverlay> path;
  std::optional<PlateOverlay> plate;
  std::optional<PathArcsOverlay> path_arcs;
  std::optional<EnvironmentOverlay> environment;
};

// Fills the elbow circle (from S, W and the link lengths; ψ = 0 from the
// elbow of joints_at(forms, 0, gc)), S, E, W and the flange for the arm at q.
OverlayData overlay_from_kinematics(const Robot& robot, const Joints& q, PsiReference ref = PsiReference::Shimizu);

// The circle alone from a flange pose and configuration: elbow_circle()
// (analysis/redundancy/elbow_circle.hpp).

// A default plate and roller for the tool at `flange`: roller axis along
// the flange's x axis, touching a plate whose normal is the flange's z axis.
PlateOverlay default_plate(const Pose& flange);

// ---- Hooks for the per-pose analysis ---------------------------------------
// The one place where the analysis' results become overlay data; the scene
// builder and `swivel render` draw whatever these return.

// Feasible ψ arcs of configuration gc at this flange pose, all joints
// (analysis/redundancy/arcs.hpp: configuration_arcs(...).all), one band.
std::vector<ArcBand> feasible_arc_bands(const Robot& robot, const SwivelForms& forms, int gc);
// Velocity manipulability ellipsoid of the arm at q: the position
// ellipsoid of seed 001 §3.2.1 (J_p of joints 1–4, eqs. (3.9)–(3.10)),
// semi-axes σ_i u_i in m/s per rad/s, centred at the wrist centre W
// (analysis/metrics/manipulability.hpp).
std::optional<EllipsoidOverlay> velocity_manipulability_ellipsoid(const Robot& robot, const Joints& q);
// Translational compliance ellipsoid at the flange: the block C_tt of
// C = J K_θ⁻¹ Jᵀ (seed 000 eq. (88)); semi-axes λ_i u_i of C_tt, the
// displacement under a unit force, in m/N (analysis/metrics/stiffness.hpp).
std::optional<EllipsoidOverlay> compliance_ellipsoid(const Robot& robot, const Joints& q);

// ---- Hook for path studies -------------------------------------------------

// `count` path indices spread evenly from the first point to the last
// (both included; fewer when the path has fewer points).
std::vector<int> path_circle_points(int path_points, int count);

// The circles at `circle_count` path points (path_circle_points) and the
// elbow curves of a study's path at one placement (`profile`, from
// profile_at(study, ...)): the plan's and the best constant ψ's (their
// steps' q through fk) and the pointwise optimum's (joints_at of its
// (ψ, gc) through fk), cut where the arm could not follow it at the
// study's tool speed. ψ in the study's reference, as the analysis' forms.
// Nothing when the path is unreachable.
PathArcsOverlay path_arcs_overlay(const Study& study, const ProfileResults& profile, int circle_count = 12);

}  // namespace swivel
