// Renders of the arm at the start and end of each study's planned path,
// with the overlays (seed 000 fig. 27), through the Embree backend.
#include <cairo.h>

#include <array>

#include "analysis/kinematics/kinematics.hpp"
#include "render/embree/embree_renderer.hpp"
#include "meshes/builtin_iiwa.hpp"
#include "render/scene/environment_overlay.hpp"
#include "render/scene/overlay_assembly.hpp"
#include "render/scene/renderer.hpp"
#include "render/scene/scene_builder.hpp"
#include "reports/charts/legend.hpp"
#include "reports/report/report_sections.hpp"
#include <filesystem>

#include "meshes/robot_visual.hpp"

namespace swivel::report {

namespace {

// The overlays `which` asks for (the feasible arcs, the translational
// compliance ellipsoid of seed 000 eq. (88)), with the path and its end frames.
OverlayData overlays_for(const Study& st, const ProfileResults& pr, const Joints& q, const OverlaySet& which) {
  OverlayData d = assemble_overlays(st.robot, q, st.reference, which);
  d.path = path_overlay(pr.path.poses, PathTargets::Ends);
  return d;
}

constexpr int kArcCircles = 12;

charts::Rgb rgb(const Vec3f& c) { return {c.x(), c.y(), c.z()}; }

// What the path-arc renders show, in their colours (render/scene/scene_builder.hpp).
std::vector<charts::LegendEntry> path_arc_legend() {
  using charts::LegendEntry;
  using charts::LineStyle;
  namespace pal = path_arc_palette;
  return {LegendEntry::of_line("ψ feasible (plan's configuration)", LineStyle{rgb(pal::feasible), {}, 3.0}),
          LegendEntry::of_line("an arm joint 1–4 out of its limits", LineStyle{rgb(pal::infeasible), {}, 1.4}),
          LegendEntry::of_line("only wrist joints 5–7 out", LineStyle{rgb(pal::wrist_limited), {}, 1.6}),
          LegendEntry::of_line("plan: the elbow's curve", LineStyle{rgb(pal::plan), {}, 3.0}),
          LegendEntry::of_line("pointwise optimum", LineStyle{rgb(pal::optimum), {}, 2.0}),
          LegendEntry::of_line("best constant ψ", LineStyle{rgb(pal::constant), {}, 2.0})};
}

// With a cell, the ψ within the joint limits that collide get their own colour.
std::vector<charts::LegendEntry> path_arc_legend(bool cell) {
  auto l = path_arc_legend();
  if (cell) l.insert(l.begin() + 1, charts::LegendEntry::of_line("in collision (within the limits)", charts::LineStyle{rgb(path_arc_palette::collision), {}, 3.0}));
  return l;
}

// Renders as a Cairo image surface painted into `area` (aspect kept).
void paint_image(cairo_t* cr, const Image& im, const Rect& area) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, im.width, im.height);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const uint8_t* p = im.at(x, y);
      uint32_t* px = reinterpret_cast<uint32_t*>(data + y * stride) + x;
      *px = (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | uint32_t(p[2]);
    }
  cairo_surface_mark_dirty(s);
  const double scale = std::min(area.w / im.width, area.h / im.height);
  cairo_save(cr);
  cairo_translate(cr, area.x + 0.5 * (area.w - im.width * scale), area.y);
  cairo_scale(cr, scale, scale);
  cairo_set_source_surface(cr, s, 0, 0);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(s);
}

}  // namespace

std::vector<RenderedPair> render_plans(const std::vector<StudyRun>& runs, const ReportOptions& o) {
  std::vector<RenderedPair> out;
  if (!o.renders) return out;
  auto renderer = make_embree_renderer();
  RenderSettings rs;
  rs.width = o.render_width;
  rs.height = o.render_height;
  rs.samples_per_pixel = o.render_spp;
  rs.ao_rays_per_sample = 1;
  for (const StudyRun& run : runs) {
    const ProfileResults& pr = run.shown();
    if (!pr.plan.found) continue;
    const bool thin_wall = run.study.name.rfind("seed000", 0) == 0;
    RobotVisual visual;
    std::string model = "built-in iiwa model";
    if (!o.urdf.empty()) {
      UrdfVisualOptions uo;
      uo.urdf.mesh_root = o.mesh_root;
      visual = load_urdf_visual(o.urdf, run.study.robot, uo);
      model = "link meshes of " + std::filesystem::path(o.urdf).filename().string();
    } else {
      visual = builtin_iiwa_visual(run.study.robot, BuiltinModelOptions{0.008});
    }
    // The study's cell where the shown plan's path lies (its path-attached
    // obstacles moved with it), drawn instead of the decorative plate.
    std::optional<CollisionScene> cell;
    std::optional<EnvironmentOverlay> env;
    if (run.cell) {
      cell = run.cell->scene_at(path_motion(run.study.path, pr.path));
      env = environment_overlay(cell->env);
    }
    const bool plate = thin_wall && !cell;
    SceneOptions so;
    so.overlays = parse_overlays(std::string("elbow,arcs,stiffness,path,floor") + (plate ? ",plate" : "") + (cell ? ",environment" : ""));
    so.aspect = double(rs.width) / rs.height;
    so.camera.azimuth_deg = -60;
    so.camera.elevation_deg = 20;
    RenderedPair pair;
    pair.run = &run;
    pair.model = model;
    pair.overlays = std::string("elbow circle with ψ marker and the S–E–W triangle, the feasible arcs of the drawn "
                                "configuration on the circle (green feasible, red beyond a joint limit") +
                    (cell ? ", magenta in collision" : "") +
                    "), the compliance ellipsoid at the flange, the path with its end frames" +
                    (plate ? ", the thin wall (plate and roller) and the floor"
                           : cell ? " and the study's cell (" + cell_name(run.study) + (cell->env.obstacles.empty() ? ")" : "; obstacles translucent grey)")
                                  : " and the floor");
    for (int end = 0; end < 2; ++end) {
      const PlanStep& step = end ? pr.plan.steps.back() : pr.plan.steps.front();
      OverlayData d = overlays_for(run.study, pr, step.q, so.overlays);
      if (plate) d.plate = default_plate(d.flange);
      if (cell) {
        d.environment = env;
        d.environment->colliding = colliding_obstacles(*cell, step.q);
        if (!d.arcs.empty()) mark_arc_collisions(d.arcs, *cell, swivel_forms(run.study.robot, flange_pose(run.study.robot, step.q), run.study.reference));
      }
      const Scene scene = build_scene(visual, run.study.robot, step.q, d, so);
      (end ? pair.end : pair.start) = renderer->render(scene, rs);
    }
    // The arcs along the path: circles standing at kArcCircles path points,
    // the arm at the first and the last; one camera for both.
    {
      SceneOptions ao = so;
      ao.overlays = parse_overlays("path-arcs,arc-groups,plan,plan-optimum,plan-constant,path,floor");
      ao.robot_opacity = kPlanRobotOpacity;  // the plan's elbow runs inside the arm's elbow joint
      PathArcsOverlay arcs = path_arcs_overlay(run.study, pr, kArcCircles);
      if (cell) mark_path_collisions(arcs, *cell, pr.path.poses, run.study.reference);
      pair.cell = cell.has_value();
      ao.camera = path_arcs_camera(arcs, ao.camera);
      pair.arcs_camera = ao.camera;
      for (const PathCircle& c : arcs.circles) pair.arc_points.push_back(c.point);
      std::array<OverlayData, 2> d;
      std::array<const Joints*, 2> q{&pr.plan.steps.front().q, &pr.plan.steps.back().q};
      // Framed on the vertices drawn, not on the meshes' boxes (whose
      // corners leave half the picture empty at this view).
      std::vector<Vec3> frame;
      for (int end = 0; end < 2; ++end) {
        d[end] = overlay_from_kinematics(run.study.robot, *q[end], run.study.reference);
        d[end].path = path_overlay(pr.path.poses, PathTargets::Ends);
        d[end].path_arcs = arcs;
        const auto pts = content_points(build_scene(visual, run.study.robot, *q[end], d[end], ao));
        frame.insert(frame.end(), pts.begin(), pts.end());
      }
      ao.camera_override = orbit_camera(frame, ao.camera, ao.aspect);
      for (int end = 0; end < 2; ++end)
        (end ? pair.arcs_end : pair.arcs_start) = renderer->render(build_scene(visual, run.study.robot, *q[end], d[end], ao), rs);
    }
    out.push_back(std::move(pair));
  }
  return out;
}

void add_render_section(Document& doc, const std::vector<RenderedPair>& renders) {
  if (renders.empty()) return;
  doc.section("Renders");
  doc.paragraph("The arm at the first and the last point of each planned path, ray traced with Embree from the " +
                renders.front().model +
                " (seed 000 fig. 27). The arm is drawn at the plan's (configuration, ψ) of that "
                "point; the overlays are listed in each caption.");
  for (const RenderedPair& r : renders) {
    const ProfileResults& pr = r.run->shown();
    const Study& st = r.run->study;
    const PlanStep& a = pr.plan.steps.front();
    const PlanStep& b = pr.plan.steps.back();
    const double h = (body_rect().w / 2 - 6) * r.start.height / std::max(1, r.start.width);
    doc.figure(
        h,
        [&r](cairo_t* cr, const Rect& area) {
          const double w = area.w / 2 - 4;
          paint_image(cr, r.start, {area.x, area.y, w, area.h});
          paint_image(cr, r.end, {area.x + w + 8, area.y, w, area.h});
        },
        "Study " + st.name + " at x = " + fixed(pr.x_m, 3) + " m, z = " + fixed(pr.z_m, 3) +
            " m: left, the first path point (gc " + std::to_string(a.gc) + ", ψ = " + deg(st.to_study_psi(a.psi)) +
            "); right, the last (gc " + std::to_string(b.gc) + ", ψ = " + deg(st.to_study_psi(b.psi)) +
            "), study ψ. Overlays: " + r.overlays + ". Camera azimuth −60°, elevation 20°; " +
            std::to_string(r.start.width) + " × " + std::to_string(r.start.height) + " pixels.");
    if (r.arcs_start.width == 0) continue;
    const auto legend = path_arc_legend(r.cell);
    const double legend_h = 30;
    doc.figure(
        h + legend_h,
        [&r, legend, legend_h](cairo_t* cr, const Rect& area) {
          const double w = area.w / 2 - 4, ih = area.h - legend_h;
          paint_image(cr, r.arcs_start, {area.x, area.y, w, ih});
          paint_image(cr, r.arcs_end, {area.x + w + 8, area.y, w, ih});
          const charts::Size sz = charts::legend_size(cr, legend, charts::LegendPlace::Below, area.w);
          charts::draw_legend(cr, legend, charts::LegendPlace::Below,
                              {area.x + 0.5 * std::max(0.0, area.w - sz.w), area.y + ih + 4, sz.w, sz.h});
        },
        "Study " + st.name + ": feasible swivel arcs along the path (seed 001 fig. 4.11, the chosen sequence as in "
            "fig. 4.19), at x = " + fixed(pr.x_m, 3) + " m, z = " + fixed(pr.z_m, 3) + " m; left, the arm at the first "
            "path point, right, at the last. The elbow circle of the flange pose at " +
            std::to_string(r.arc_points.size()) + " of the " + std::to_string(pr.path.poses.size()) +
            " path points, blue where the plan's configuration keeps every joint within its limits" +
            (r.cell ? std::string(" and the arm clear of the cell, magenta where it is within them but collides") : std::string()) +
            ", black where an arm joint 1–4 leaves them and grey where only a wrist joint 5–7 does; through the circles the elbow's "
            "curve along the plan (red, a bead at the plan's ψ on each circle), along the pointwise optimum "
            "(purple; cut where the arm could not follow it within the joint-speed limits) and at the best constant ψ (green" +
            (pr.best_constant.found ? std::string(")")
                                    : std::string("; absent here: no constant ψ is feasible along the whole path)")) +
            ". The arm is drawn translucent; its elbow lies on its circle at the plan's ψ. Camera azimuth " +
            fixed(r.arcs_camera.azimuth_deg, 0) + "°, elevation " + fixed(r.arcs_camera.elevation_deg, 0) +
            "° (facing the circles).");
  }
}

}  // namespace swivel::report
