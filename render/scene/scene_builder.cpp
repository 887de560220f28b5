#include "render/scene/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/core/input_error.hpp"
#include "meshes/primitives.hpp"

namespace swivel {
namespace {

constexpr double kDeg = kPi / 180.0;

Eigen::Affine3f affine(const Pose& p) {
  Eigen::Affine3f a = Eigen::Affine3f::Identity();
  a.linear() = p.R.cast<float>();
  a.translation() = p.p.cast<float>();
  return a;
}

Material overlay_material(const Vec3f& color, float opacity = 1.0f) {
  Material m;
  m.color = color;
  m.opacity = opacity;
  m.specular = 0.35f;
  m.shininess = 40.0f;
  m.casts_shadow = false;
  return m;
}

void add(Scene& s, TriangleMesh&& mesh, const Material& m) {
  if (mesh.empty()) return;
  s.instances.push_back({std::make_shared<const TriangleMesh>(std::move(mesh)), Eigen::Affine3f::Identity(), m});
}

// Arcs [lo, hi] of a normalized set, joined across ±π into one arc that
// may end beyond π (the circle is one piece there).
std::vector<std::pair<double, double>> circle_arcs(const IntervalSet& set) {
  std::vector<std::pair<double, double>> out;
  for (const auto& i : set)
    if (i.hi > i.lo) out.push_back({i.lo, i.hi});
  if (out.size() >= 2 && out.front().first <= -kPi + 1e-9 && out.back().second >= kPi - 1e-9) {
    out.back().second = out.front().second + 2.0 * kPi;
    out.erase(out.begin());
  }
  return out;
}

void add_elbow_overlays(Scene& s, const OverlayData& o, const SceneOptions& opt) {
  const double tube = 0.0045;
  const Vec3f dark = palette::dark_grey;
  // S–E–W triangle: a translucent sheet with its edges and corners.
  {
    Material sheet = overlay_material(Vec3f(0.55f, 0.68f, 0.95f), 0.28f);
    sheet.specular = 0.1f;
    add(s, triangle(o.shoulder, o.elbow, o.wrist), sheet);
    TriangleMesh edges = cylinder(o.shoulder, o.elbow, 0.0035, 12, false);
    edges.append(cylinder(o.elbow, o.wrist, 0.0035, 12, false));
    edges.append(cylinder(o.shoulder, o.wrist, 0.0025, 12, false));
    for (const Vec3& p : {o.shoulder, o.elbow, o.wrist}) edges.append(sphere(p, 0.011, 20, 10));
    add(s, std::move(edges), overlay_material(dark));
  }
  if (!o.elbow_circle) return;
  const ElbowCircle& c = *o.elbow_circle;
  const bool have_arcs = opt.overlays.arcs && !o.arcs.empty();
  if (!have_arcs)
    add(s, torus_arc(c.centre, c.normal, c.zero_dir, c.radius_m, tube, -kPi, kPi, 12), overlay_material(palette::elbow_circle));
  // ψ marker: spokes from the centre to ψ = 0 and to the elbow, and the
  // angle between them as a small arc.
  {
    TriangleMesh m = sphere(c.centre, 0.008, 16, 8);
    m.append(cylinder(c.centre, c.point(0.0), 0.0022, 10, false));
    add(s, std::move(m), overlay_material(Vec3f(0.45f, 0.46f, 0.48f)));
    TriangleMesh a = cylinder(c.centre, c.point(c.psi), 0.0028, 10, false);
    const double lo = std::min(0.0, c.psi), hi = std::max(0.0, c.psi);
    if (hi - lo > 1e-3) a.append(torus_arc(c.centre, c.normal, c.zero_dir, 0.3 * c.radius_m, 0.003, lo, hi, 10));
    add(s, std::move(a), overlay_material(palette::elbow_circle));
  }
  if (have_arcs) {
    int ring = 0;
    for (const ArcBand& band : o.arcs) {
      const double radius = band.drawn_configuration ? c.radius_m : c.radius_m + 0.022 * (++ring);
      const double r_ok = band.drawn_configuration ? 1.9 * tube : 1.3 * tube;
      const double r_bad = band.drawn_configuration ? 1.1 * tube : 0.8 * tube;
      TriangleMesh ok, bad, hit;
      const IntervalSet feasible = normalized(band.feasible);
      // Within the limits: green where free, magenta where the arm collides.
      const IntervalSet collided = normalized(intersect(feasible, normalized(band.collided)));
      const IntervalSet free = collided.empty() ? feasible : normalized(intersect(feasible, complement(collided)));
      for (auto [lo, hi] : circle_arcs(free))
        ok.append(torus_arc(c.centre, c.normal, band.zero_dir, radius, r_ok, lo, hi, 14, true));
      for (auto [lo, hi] : circle_arcs(collided))
        hit.append(torus_arc(c.centre, c.normal, band.zero_dir, radius, r_ok, lo, hi, 14, false));
      for (auto [lo, hi] : circle_arcs(complement(feasible)))
        bad.append(torus_arc(c.centre, c.normal, band.zero_dir, radius, r_bad, lo, hi, 12, false));
      add(s, std::move(ok), overlay_material(palette::feasible));
      add(s, std::move(hit), overlay_material(environment_palette::collision));
      add(s, std::move(bad), overlay_material(palette::infeasible));
    }
  }
}

// Seed 001 figs. 4.11 and 4.19: the circles standing along the path, their
// feasible arcs thick and blue over the thin black circle, and the elbow
// curves as tubes through them; a bead where the plan meets each circle.
void add_path_arcs(Scene& s, const PathArcsOverlay& p, const OverlaySet& ov) {
  // The curves are thicker than the circles: where a curve runs along
  // neighbouring circles it must not vanish inside them.
  const double thin = 0.0018, thick = 0.0034;
  if (ov.path_arcs) {
    TriangleMesh ok, bad, wrist, hit;
    for (const PathCircle& pc : p.circles) {
      const ElbowCircle& c = pc.circle;
      const IntervalSet feasible = normalized(pc.feasible);
      // Within the limits: blue where free, magenta where the arm collides.
      const IntervalSet collided = normalized(intersect(feasible, normalized(pc.collided)));
      const IntervalSet free = collided.empty() ? feasible : normalized(intersect(feasible, complement(collided)));
      for (auto [lo, hi] : circle_arcs(free))
        ok.append(torus_arc(c.centre, c.normal, c.zero_dir, c.radius_m, thick, lo, hi, 12, true));
      for (auto [lo, hi] : circle_arcs(collided))
        hit.append(torus_arc(c.centre, c.normal, c.zero_dir, c.radius_m, thick, lo, hi, 12, false));
      const IntervalSet off = complement(feasible);
      // With groups: where the arm joints 1–4 hold but a wrist joint breaks its limit.
      const IntervalSet wrist_only = ov.arc_groups ? intersect(off, normalized(pc.arm)) : IntervalSet{};
      const IntervalSet arm_off = ov.arc_groups ? complement(normalized(pc.arm)) : off;
      for (auto [lo, hi] : circle_arcs(normalized(arm_off)))
        bad.append(torus_arc(c.centre, c.normal, c.zero_dir, c.radius_m, thin, lo, hi, 8, false));
      for (auto [lo, hi] : circle_arcs(normalized(wrist_only)))
        wrist.append(torus_arc(c.centre, c.normal, c.zero_dir, c.radius_m, 1.25 * thin, lo, hi, 8, false));
    }
    add(s, std::move(ok), overlay_material(path_arc_palette::feasible));
    add(s, std::move(bad), overlay_material(path_arc_palette::infeasible));
    add(s, std::move(wrist), overlay_material(path_arc_palette::wrist_limited));
    add(s, std::move(hit), overlay_material(path_arc_palette::collision));
  }
  auto curves = [&](const std::vector<std::vector<Vec3>>& lines, double radius, const Vec3f& color) {
    TriangleMesh m;
    for (const auto& l : lines) m.append(tube(l, radius, 12, true));
    add(s, std::move(m), overlay_material(color));
  };
  if (ov.plan_constant) curves(p.constant, 0.0052, path_arc_palette::constant);
  if (ov.plan_optimum) curves(p.optimum, 0.0052, path_arc_palette::optimum);
  if (ov.plan) {
    curves(p.plan, 0.0068, path_arc_palette::plan);
    TriangleMesh beads;
    for (const PathCircle& pc : p.circles)
      if (pc.planned) beads.append(sphere(pc.circle.point(pc.circle.psi), 0.0110, 16, 8));
    add(s, std::move(beads), overlay_material(path_arc_palette::plan));
  }
}

void add_ellipsoid(Scene& s, const EllipsoidOverlay& e, double scale, double auto_m, const Vec3f& color) {
  Mat3 A = e.axes;
  double k = scale;
  if (!(k > 0)) {
    double longest = 0;
    for (int i = 0; i < 3; ++i) longest = std::max(longest, A.col(i).norm());
    k = longest > 0 ? auto_m / longest : 0;
  }
  A *= k;
  if (!(A.norm() > 1e-9) || !A.allFinite()) return;
  Material shell = overlay_material(color, 0.25f);
  shell.specular = 0.5f;
  shell.shininess = 80.0f;
  add(s, ellipsoid(e.centre, A, 64, 32), shell);
  // Principal semi-axes as thin rods through the centre.
  TriangleMesh rods;
  for (int i = 0; i < 3; ++i)
    if (A.col(i).norm() > 1e-6) rods.append(cylinder(e.centre - A.col(i), e.centre + A.col(i), 0.0018, 8, true));
  rods.append(sphere(e.centre, 0.005, 12, 6));
  add(s, std::move(rods), overlay_material(0.6f * color));
}

// The obstacles, translucent neutral grey (magenta while the drawn arm
// touches them), so that the arm and the arcs behind them stay visible.
void add_obstacles(Scene& s, const EnvironmentOverlay& e) {
  for (const EnvironmentOverlay::Solid& o : e.obstacles) {
    const bool hit = std::find(e.colliding.begin(), e.colliding.end(), o.name) != e.colliding.end();
    Material m = overlay_material(hit ? environment_palette::collision : environment_palette::obstacle,
                                  hit ? 0.7f : environment_palette::obstacle_opacity);
    m.specular = 0.15f;
    m.shininess = 24.0f;
    s.instances.push_back({o.mesh, affine(o.pose), m});
  }
}

// The table (the half-space z ≤ floor_z_m) as a 4 cm slab under what the
// picture frames (`frame`: the content's points), 0.15 m beyond it on
// every side; magenta while the arm touches it.
void add_table(Scene& s, const EnvironmentOverlay& e, const std::vector<Vec3>& frame) {
  if (!e.floor_z_m) return;
  Eigen::Vector2d lo(-0.3, -0.3), hi(0.3, 0.3);  // the robot's base at least
  for (const Vec3& p : frame) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
  const double margin = 0.15, thick = 0.04, z = *e.floor_z_m - 0.002;  // just under the floor grid at floor_z_m
  Pose centre;
  centre.p = Vec3(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), z - 0.5 * thick);
  const Vec3 half(0.5 * (hi.x() - lo.x()) + margin, 0.5 * (hi.y() - lo.y()) + margin, 0.5 * thick);
  const bool hit = std::find(e.colliding.begin(), e.colliding.end(), "floor") != e.colliding.end();
  Material m = overlay_material(hit ? environment_palette::collision : environment_palette::table);
  m.specular = 0.05f;
  add(s, box(centre, half), m);
}

}  // namespace

OverlaySet parse_overlays(const std::string& text) {
  static const char* const kAllowed =
      "elbow, arcs, ellipsoid, stiffness, path, axes, floor, environment, plate, path-arcs, arc-groups, plan, "
      "plan-optimum, "
      "plan-constant, all, none";
  OverlaySet o;
  std::stringstream ss(text);
  std::string w;
  bool any = false;
  while (std::getline(ss, w, ',')) {
    any = true;
    if (w == "all") {
      o.elbow = o.arcs = o.ellipsoid = o.stiffness = o.path = o.axes = o.floor = o.environment = true;
    } else if (w == "none") {
      o = OverlaySet{};
    } else if (w == "elbow") o.elbow = true;
    else if (w == "arcs") o.arcs = true;
    else if (w == "ellipsoid") o.ellipsoid = true;
    else if (w == "stiffness") o.stiffness = true;
    else if (w == "path") o.path = true;
    else if (w == "axes") o.axes = true;
    else if (w == "floor") o.floor = true;
    else if (w == "environment") o.environment = true;
    else if (w == "plate") o.plate = true;
    else if (w == "path-arcs") o.path_arcs = true;
    else if (w == "arc-groups") o.path_arcs = o.arc_groups = true;
    else if (w == "plan") o.plan = true;
    else if (w == "plan-optimum") o.plan_optimum = true;
    else if (w == "plan-constant") o.plan_constant = true;
    else
      throw InputError("--overlays: unknown overlay '" + w + "' (allowed: " + kAllowed + ")");
  }
  if (!any) throw InputError(std::string("--overlays: empty (allowed: ") + kAllowed + ")");
  return o;
}

Camera orbit_camera(const std::vector<Vec3>& points, const CameraSpec& spec, double aspect) {
  Camera cam;
  cam.fov_y_deg = spec.fov_y_deg;
  const double az = spec.azimuth_deg * kDeg, el = spec.elevation_deg * kDeg;
  const Vec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 forward = -dir;
  Vec3 right = forward.cross(Vec3::UnitZ());
  if (right.norm() < 1e-9) right = Vec3::UnitX();
  right.normalize();
  const Vec3 up = right.cross(forward);
  if (points.empty()) {
    cam.target = Vec3(0, 0, 0.5);
    cam.eye = cam.target + (spec.distance_m > 0 ? spec.distance_m : 3.0) * dir;
    return cam;
  }
  // Target: the middle of the points' extent across and along the view.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const Vec3& p : points) {
    const Eigen::Vector3d c(p.dot(right), p.dot(up), p.dot(forward));
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  const Vec3 target = mid.x() * right + mid.y() * up + mid.z() * forward;
  double d = spec.distance_m;
  if (!(d > 0)) {
    // The nearest eye on the ray target + t·dir that sees every point, 5 % margin.
    const double ty = std::tan(0.5 * spec.fov_y_deg * kDeg) / 1.05, tx = ty * aspect;
    d = 0.3;
    for (const Vec3& p : points) {
      const Vec3 r = p - target;
      d = std::max(d, std::abs(r.dot(right)) / tx - r.dot(forward));
      d = std::max(d, std::abs(r.dot(up)) / ty - r.dot(forward));
    }
  }
  cam.target = target;
  cam.eye = target + d * dir;
  return cam;
}

Camera orbit_camera(const Bounds& frame, const CameraSpec& spec, double aspect) {
  std::vector<Vec3> corners;
  if (!frame.empty())
    for (int k = 0; k < 8; ++k)
      corners.emplace_back((k & 1 ? frame.hi : frame.lo).x(), (k & 2 ? frame.hi : frame.lo).y(),
                           (k & 4 ? frame.hi : frame.lo).z());
  return orbit_camera(corners, spec, aspect);
}

CameraSpec path_arcs_camera(const PathArcsOverlay& arcs, const CameraSpec& base) {
  Vec3 n = Vec3::Zero();
  for (const PathCircle& c : arcs.circles) n += c.circle.normal.z() >= 0 ? c.circle.normal : Vec3(-c.circle.normal);
  if (!(n.norm() > 1e-9)) return base;
  n.normalize();
  // Of the two sides, the one the planned elbows lean towards: the arm's
  // body then lies behind them rather than in front.
  Vec3 lean = Vec3::Zero();
  for (const PathCircle& c : arcs.circles) lean += c.circle.point(c.circle.psi) - c.circle.centre;
  CameraSpec spec = base;
  spec.elevation_deg = std::clamp(std::asin(std::clamp(n.z(), -1.0, 1.0)) / kDeg, 25.0, 50.0);
  const double az0 = std::atan2(n.y(), n.x()) / kDeg, el = spec.elevation_deg * kDeg;
  double best = -1e30;
  for (double off : {30.0, -30.0}) {
    const double az = (az0 + off) * kDeg;
    const Vec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    if (dir.dot(lean) > best + 1e-12) {
      best = dir.dot(lean);
      spec.azimuth_deg = std::remainder(az0 + off, 360.0);
    }
  }
  return spec;
}

Bounds content_bounds(const Scene& scene) {
  Bounds b;
  for (const auto& in : scene.instances)
    if (in.mesh && in.material.grid_spacing_m <= 0 && in.material.fade_end_m <= 0) {
      const Bounds m = in.mesh->bounds();
      for (int k = 0; k < 8; ++k)
        b.add(in.transform * Vec3f((k & 1 ? m.hi : m.lo).x(), (k & 2 ? m.hi : m.lo).y(), (k & 4 ? m.hi : m.lo).z()));
    }
  return b;
}

std::vector<Vec3> content_points(const Scene& scene, size_t stride) {
  std::vector<Vec3> out;
  stride = std::max<size_t>(1, stride);
  for (const auto& in : scene.instances)
    if (in.mesh && in.material.grid_spacing_m <= 0 && in.material.fade_end_m <= 0)
      for (size_t i = 0; i < in.mesh->positions.size(); i += stride)
        out.push_back((in.transform * in.mesh->positions[i]).cast<double>());
  return out;
}

std::vector<Light> studio_lights(const CameraSpec& spec) {
  auto from = [](double az_deg, double el_deg) {
    const double az = az_deg * kDeg, el = el_deg * kDeg;
    return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  };
  std::vector<Light> lights(3);
  lights[0].direction = from(spec.azimuth_deg - 40.0, 55.0);  // key: upper left of the camera, casts the shadow
  lights[0].intensity = 0.95f;
  lights[0].color = Vec3f(1.0f, 0.98f, 0.95f);
  lights[1].direction = from(spec.azimuth_deg + 70.0, 20.0);  // fill, from the right
  lights[1].intensity = 0.25f;
  lights[1].color = Vec3f(0.92f, 0.95f, 1.0f);
  lights[1].shadows = false;
  lights[2].direction = from(spec.azimuth_deg + 170.0, 35.0);  // rim, from behind
  lights[2].intensity = 0.30f;
  lights[2].shadows = false;
  return lights;
}

Scene build_scene(const RobotVisual& visual, const Robot& robot, const Joints& q, const OverlayData& o,
                  const SceneOptions& opt) {
  Scene s;
  const ArmFrames a = fk(robot, q);
  std::vector<Vec3> frame;  // what the camera must see: corners of the parts' boxes, overlay boxes
  s.instances.reserve(visual.parts.size() + 16);
  for (size_t i = 0; i < visual.parts.size(); ++i) {
    const VisualPart& part = visual.parts[i];
    Instance in;
    in.mesh = part.mesh;
    in.transform = affine(visual.part_pose(i, a));
    in.material = part.material;
    in.material.opacity *= static_cast<float>(opt.robot_opacity);
    for (int k = 0; k < 8; ++k) {
      const Vec3f c((k & 1 ? part.bounds.hi : part.bounds.lo).x(), (k & 2 ? part.bounds.hi : part.bounds.lo).y(),
                    (k & 4 ? part.bounds.hi : part.bounds.lo).z());
      frame.push_back((in.transform * c).cast<double>());
    }
    s.instances.push_back(std::move(in));
  }
  const size_t robot_end = s.instances.size();

  const OverlaySet& ov = opt.overlays;
  if (ov.elbow || ov.arcs) add_elbow_overlays(s, o, opt);
  if (ov.ellipsoid && o.manipulability)
    add_ellipsoid(s, *o.manipulability, opt.manipulability_scale, opt.auto_ellipsoid_m, palette::manipulability);
  if (ov.stiffness && o.compliance)
    add_ellipsoid(s, *o.compliance, opt.compliance_scale, opt.auto_ellipsoid_m, palette::compliance);
  if (ov.path && o.path) {
    add(s, tube(o.path->points, 0.004, 12, true), overlay_material(palette::path));
    TriangleMesh frames;
    for (const Pose& t : o.path->targets) frames.append(triad(t, 0.05, 0.0022));
    add(s, std::move(frames), overlay_material(Vec3f(1, 1, 1)));
  }
  if (o.path_arcs && (ov.path_arcs || ov.plan || ov.plan_optimum || ov.plan_constant))
    add_path_arcs(s, *o.path_arcs, ov);
  if (ov.axes) {
    TriangleMesh m = triad(Pose{}, 0.22, 0.005);
    m.append(triad(o.flange, 0.10, 0.0032));
    add(s, std::move(m), overlay_material(Vec3f(1, 1, 1)));
  }
  if (ov.plate) {
    const PlateOverlay p = o.plate ? *o.plate : default_plate(o.flange);
    Material plate = overlay_material(Vec3f(0.70f, 0.72f, 0.75f), 0.55f);
    add(s, box(p.plate, p.half_extents), plate);
    Material roller = overlay_material(Vec3f(0.80f, 0.12f, 0.10f));
    roller.casts_shadow = true;
    const Vec3 ax = 0.5 * p.roller_length_m * p.roller.R.col(2);
    add(s, cylinder(p.roller.p - ax, p.roller.p + ax, p.roller_radius_m, 40, true), roller);
  }
  for (size_t i = robot_end; i < s.instances.size(); ++i) {
    const Bounds b = s.instances[i].mesh->bounds(s.instances[i].transform);
    for (int k = 0; k < 8; ++k)
      frame.emplace_back((k & 1 ? b.hi : b.lo).x(), (k & 2 ? b.hi : b.lo).y(), (k & 4 ? b.hi : b.lo).z());
  }
  if (ov.environment && o.environment) {
    // The camera frames the arm and its overlays with the obstacles' parts
    // within 0.25 m of them: a wall or a post beside the arm shows, a far
    // one does not shrink the arm.
    Bounds near;
    for (const Vec3& p : frame) near.add(p.cast<float>());
    near.lo -= Vec3f::Constant(0.25f), near.hi += Vec3f::Constant(0.25f);
    const size_t first = s.instances.size();
    add_obstacles(s, *o.environment);
    for (size_t i = first; i < s.instances.size(); ++i) {
      Bounds b = s.instances[i].mesh->bounds(s.instances[i].transform);
      b.lo = b.lo.cwiseMax(near.lo), b.hi = b.hi.cwiseMin(near.hi);
      if (b.lo.x() > b.hi.x() || b.lo.y() > b.hi.y() || b.lo.z() > b.hi.z()) continue;
      for (int k = 0; k < 8; ++k)
        frame.emplace_back((k & 1 ? b.hi : b.lo).x(), (k & 2 ? b.hi : b.lo).y(), (k & 4 ? b.hi : b.lo).z());
    }
  }

  if (ov.environment && o.environment) add_table(s, *o.environment, frame);
  if (ov.floor) {
    Material fl;
    fl.color = Vec3f(0.82f, 0.83f, 0.84f);
    fl.specular = 0.0f;
    fl.casts_shadow = false;
    fl.grid_spacing_m = 0.1f;
    fl.grid_line_m = 0.003f;
    fl.grid_color = Vec3f(0.64f, 0.66f, 0.69f);
    fl.fade_start_m = 1.0f;
    fl.fade_end_m = 2.4f;
    // On the environment's table top when it has one.
    const double floor_z = ov.environment && o.environment && o.environment->floor_z_m ? *o.environment->floor_z_m : 0.0;
    add(s, floor_quad(2.5, floor_z), fl);
  }
  s.camera = opt.camera_override ? *opt.camera_override : orbit_camera(frame, opt.camera, opt.aspect);
  s.lights = studio_lights(opt.camera);
  return s;
}

}  // namespace swivel
