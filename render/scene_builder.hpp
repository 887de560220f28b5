// From (robot visual, q, analysis results, options) to a Scene: the robot's
// parts at their fk() poses, the overlays as meshes, a camera and lights.
// Rebuilding for a new q only moves the robot's instances (their meshes are
// shared) and regenerates the small overlay meshes.
#pragma once

#include <optional>
#include <string>

#include "meshes/robot_visual.hpp"
#include "render/overlay_data.hpp"
#include "render/scene.hpp"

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
};

// "elbow,arcs,ellipsoid,stiffness,path,axes,floor,plate", "all" or "none";
// throws InputError "--overlays: ..." naming the allowed words.
OverlaySet parse_overlays(const std::string& text);

struct CameraSpec {
  double azimuth_deg = -50.0;   // about z from +x: where the camera stands
  double elevation_deg = 18.0;  // above the horizon
  double distance_m = 0.0;      // 0: frame the whole arm
  double fov_y_deg = 30.0;
};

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

// The box around everything but the floor (for one camera over many frames).
Bounds content_bounds(const Scene& scene);

// Key, fill and rim lights placed relative to the camera's azimuth so that
// the visible side is lit and the shadow falls behind the arm.
std::vector<Light> studio_lights(const CameraSpec& spec);

}  // namespace swivel
