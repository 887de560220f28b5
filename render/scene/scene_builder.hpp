// From (robot visual, q, analysis results, options) to a Scene: the robot's
// parts at their fk() poses, the overlays as meshes, a camera and lights.
// Rebuilding for a new q only moves the robot's instances (their meshes are
// shared) and regenerates the small overlay meshes.
#pragma once

#include <optional>
#include <string>

#include "meshes/robot_visual.hpp"
#include "render/scene/overlay_data.hpp"
#include "render/scene/scene.hpp"

namespace swivel {

struct OverlaySet {
  bool elbow = false;       // elbow circle, ψ marker, S–E–W triangle
  bool arcs = false;        // feasible arcs on the circle (needs OverlayData::arcs)
  bool ellipsoid = false;   // velocity manipulability ellipsoid
  bool stiffness = false;   // compliance ellipsoid
  bool path = false;
  bool axes = false;        // base and flange frames
  bool floor = false;
  bool plate = false;       // seed 000's plate and roller (not part of "all")
  // A study's path (OverlayData::path_arcs; not part of "all"):
  bool path_arcs = false;      // elbow circles along the path with the feasible arcs of the plan's configuration
  bool arc_groups = false;     // their infeasible part split by limiting group: arm (joints 1–4) or wrist only (5–7)
  bool plan = false;           // the plan's elbow curve through the circles
  bool plan_optimum = false;   // the pointwise optimum's elbow curve
  bool plan_constant = false;  // the best constant ψ's elbow curve
  // A collision environment (OverlayData::environment): the table and the
  // obstacles. Part of "all"; without an environment nothing is drawn.
  bool environment = false;
};

// "elbow,arcs,ellipsoid,stiffness,path,axes,floor,environment,plate,path-arcs,
// arc-groups,plan,plan-optimum,plan-constant", "all" or "none"; throws
// InputError "--overlays: ..." naming the allowed words.
OverlaySet parse_overlays(const std::string& text);

// Colours of the path-arc overlays (sRGB), shared with the report's legend:
// seed 001 fig. 4.11 draws the feasible elbow positions in blue on black
// circles, fig. 4.19 the chosen sequence in red.
namespace path_arc_palette {
inline const Vec3f feasible{0.14f, 0.36f, 0.86f};
inline const Vec3f infeasible{0.08f, 0.08f, 0.09f};     // any joint (or, with arc-groups, an arm joint 1–4)
inline const Vec3f wrist_limited{0.60f, 0.60f, 0.62f};  // with arc-groups: joints 1–4 fine, a wrist joint 5–7 not
inline const Vec3f plan{0.88f, 0.08f, 0.08f};
inline const Vec3f optimum{0.56f, 0.24f, 0.82f};
inline const Vec3f constant{0.10f, 0.60f, 0.30f};
// Within the joint limits but in collision (environment_overlay.hpp).
inline const Vec3f collision{0.86f, 0.12f, 0.68f};
}  // namespace path_arc_palette

// Colours of the collision environment (sRGB): the elbow circle's arcs are
// green where free, red beyond a joint limit (meshes/mesh.hpp palette) and
// magenta where the arm collides; obstacles neutral grey, translucent, in
// magenta while the drawn arm touches them; the table a warm grey slab.
namespace environment_palette {
inline const Vec3f collision{0.86f, 0.12f, 0.68f};
inline const Vec3f obstacle{0.55f, 0.57f, 0.61f};
constexpr float obstacle_opacity = 0.55f;
inline const Vec3f table{0.62f, 0.60f, 0.56f};
}  // namespace environment_palette

struct CameraSpec {
  double azimuth_deg = -50.0;   // about z from +x: where the camera stands
  double elevation_deg = 18.0;  // above the horizon
  double distance_m = 0.0;      // 0: frame the whole arm
  double fov_y_deg = 30.0;
};

// The arm's opacity where a plan's elbow curve is drawn (it runs inside the
// arm's elbow joint): the report's figures, `swivel render` by default.
constexpr double kPlanRobotOpacity = 0.4;

struct SceneOptions {
  OverlaySet overlays;
  CameraSpec camera;
  double aspect = 16.0 / 9.0;   // of the image: framing uses it
  double robot_opacity = 1.0;
  // Display scales of the ellipsoids: metres drawn per unit of the
  // quantity. 0: the largest semi-axis is drawn `auto_ellipsoid_m` long.
  double manipulability_scale = 0.15;  // m per (m/s)/(rad/s)
  double compliance_scale = 0.0;
  double auto_ellipsoid_m = 0.15;
  // Set: this camera instead of orbit framing (animations keep one view).
  std::optional<Camera> camera_override;
};

Scene build_scene(const RobotVisual& visual, const Robot& robot, const Joints& q, const OverlayData& overlays,
                  const SceneOptions& options);

// A camera at azimuth/elevation looking at the middle of `points` (their
// extent across the view), at distance_m or, for 0, the nearest distance
// at which every point lies inside the view with a 5 % margin.
Camera orbit_camera(const std::vector<Vec3>& points, const CameraSpec& spec, double aspect);
Camera orbit_camera(const Bounds& frame, const CameraSpec& spec, double aspect);

// A view onto the elbow circles along a path: from the side the circles
// face (their mean normal u_sw, turned up), 30° off that axis about z so
// that the upper arm is not seen end-on — to the side the planned elbows
// lean towards from the circles' centres — elevation clamped to 25°..50°;
// `base`'s distance and field of view. `base` unchanged without circles.
CameraSpec path_arcs_camera(const PathArcsOverlay& arcs, const CameraSpec& base = {});

// The box around everything but the floor (for one camera over many frames).
Bounds content_bounds(const Scene& scene);
// Every `stride`-th vertex of everything but the floor, in world
// coordinates: a tighter frame for orbit_camera than the boxes' corners.
std::vector<Vec3> content_points(const Scene& scene, size_t stride = 8);

// Key, fill and rim lights placed relative to the camera's azimuth so that
// the visible side is lit and the shadow falls behind the arm.
std::vector<Light> studio_lights(const CameraSpec& spec);

}  // namespace swivel
