// The explorer's state → analysis → scene step (app/gui/gui_state.hpp),
// without a window: a change of ψ or of the configuration changes the
// scene as it must, and the live figures are the CLI's numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/robot_file.hpp"
#include "app/gui/gui_state.hpp"
#include "meshes/builtin_iiwa.hpp"

using namespace swivel;
using namespace swivel::gui;

namespace {

const GuiModel& model() {
  static const GuiModel m = [] {
    const Robot r = load_robot("iiwa7");
    return make_model(r, builtin_iiwa_visual(r, {0.02}));
  }();
  return m;
}

GuiState start_state() {
  GuiState s;  // flange at (0.5, 0, 0.5) pointing down
  s.overlays = OverlayToggles{};
  s.overlays.floor = false;
  return s;
}

// The middle of the widest feasible arc of gc.
double feasible_psi(const PoseAnalysis& pa, int gc) {
  GuiState s = start_state();
  s.gc = gc;
  s.psi = 1e9;  // not in any arc: feasible_start_psi picks the middle of the widest
  s.psi = feasible_start_psi(model(), s);
  EXPECT_TRUE(contains(pa.arcs.gc[gc].all, s.psi));
  return s.psi;
}

size_t triangles_of_color(const Scene& sc, const Vec3f& c) {
  size_t n = 0;
  for (const Instance& in : sc.instances)
    if ((in.material.color - c).norm() < 1e-6f) n += in.mesh->triangle_count();
  return n;
}

}  // namespace

TEST(GuiState, ChangingPsiMovesTheElbowAndOnlyTheArmAfterTheShoulder) {
  const GuiModel& m = model();
  GuiState s = start_state();
  const PoseAnalysis pa = analyze_pose(m, target_pose(s), s.k_u_direction, s.priority, 73);
  ASSERT_TRUE(pa.reachable);
  const Interval arc = arc_containing(pa.arcs.gc[0].all, feasible_psi(pa, 0));
  const double psi1 = arc.lo + 0.3 * arc.width(), psi2 = arc.lo + 0.7 * arc.width();
  const PsiAnalysis a1 = analyze_psi(m, pa, wrap_angle(psi1), 0, s.k_u_direction, s.priority);
  const PsiAnalysis a2 = analyze_psi(m, pa, wrap_angle(psi2), 0, s.k_u_direction, s.priority);
  ASSERT_TRUE(a1.figures.within_limits && a2.figures.within_limits);
  EXPECT_GT((a1.overlays.elbow - a2.overlays.elbow).norm(), 0.02);
  EXPECT_LT((a1.overlays.wrist - a2.overlays.wrist).norm(), 1e-9);   // W is fixed by the pose
  EXPECT_LT((a1.overlays.flange.p - a2.overlays.flange.p).norm(), 1e-9);
  // The elbow circle's marker follows ψ.
  ASSERT_TRUE(a1.overlays.elbow_circle && a2.overlays.elbow_circle);
  EXPECT_LT((a1.overlays.elbow_circle->point(a1.overlays.elbow_circle->psi) - a1.overlays.elbow).norm(), 1e-6);

  const Scene s1 = state_scene(m, s, a1, 16.0 / 9), s2 = state_scene(m, s, a2, 16.0 / 9);
  ASSERT_EQ(s1.instances.size(), s2.instances.size());
  for (size_t i = 0; i < m.visual.parts.size(); ++i) {
    const double moved = (s1.instances[i].transform.matrix() - s2.instances[i].transform.matrix()).norm();
    if (m.visual.parts[i].body == 0) {
      EXPECT_LT(moved, 1e-6) << m.visual.parts[i].name;  // the base stays
    }
    if (m.visual.parts[i].body == 4) {
      EXPECT_GT(moved, 1e-3) << m.visual.parts[i].name;  // the elbow link moves
    }
    EXPECT_FLOAT_EQ(s1.instances[i].material.opacity, m.visual.parts[i].material.opacity);
  }
  // The camera is the view's, not re-framed: it does not jump with ψ.
  EXPECT_LT((s1.camera.eye - s2.camera.eye).norm(), 1e-12);
}

TEST(GuiState, ChangingTheConfigurationChangesTheArcsColouring) {
  const GuiModel& m = model();
  GuiState s = start_state();
  s.overlays = {false, true, false, false, false, false, false};  // arcs only (they need the circle)
  s.overlays.elbow = true;
  const PoseAnalysis pa = analyze_pose(m, target_pose(s), s.k_u_direction, s.priority, 73);
  ASSERT_TRUE(pa.reachable);
  int a = -1, b = -1;  // two configurations with some, but different, feasible ψ
  for (int g = 0; g < 8 && b < 0; ++g) {
    if (!pa.feasible_any[g]) continue;
    if (a < 0) a = g;
    else if (std::abs(measure(pa.arcs.gc[g].all) - measure(pa.arcs.gc[a].all)) > 0.05) b = g;
  }
  ASSERT_GE(b, 0) << "need two configurations with different arcs at this pose";
  const PsiAnalysis pa_a = analyze_psi(m, pa, feasible_psi(pa, a), a, s.k_u_direction, s.priority);
  const PsiAnalysis pa_b = analyze_psi(m, pa, feasible_psi(pa, b), b, s.k_u_direction, s.priority);
  ASSERT_EQ(pa_a.overlays.arcs.size(), 1u);
  EXPECT_EQ(pa_a.overlays.arcs[0].gc, a);
  EXPECT_EQ(pa_b.overlays.arcs[0].gc, b);
  const Scene sa = state_scene(m, s, pa_a, 1.5), sb = state_scene(m, s, pa_b, 1.5);
  const size_t green_a = triangles_of_color(sa, palette::feasible), green_b = triangles_of_color(sb, palette::feasible);
  const size_t red_a = triangles_of_color(sa, palette::infeasible), red_b = triangles_of_color(sb, palette::infeasible);
  EXPECT_GT(green_a, 0u);
  EXPECT_GT(green_b, 0u);
  EXPECT_NE(green_a, green_b);  // more or less of the circle is green
  EXPECT_NE(red_a, red_b);
  // Overlays off: no arcs at all.
  s.overlays = {};
  s.overlays.elbow = s.overlays.arcs = false;
  EXPECT_EQ(triangles_of_color(state_scene(m, s, pa_a, 1.5), palette::feasible), 0u);
}

TEST(GuiState, AnInfeasibleArmIsFlaggedAndDrawnTranslucent) {
  const GuiModel& m = model();
  GuiState s = start_state();
  const PoseAnalysis pa = analyze_pose(m, target_pose(s), s.k_u_direction, s.priority, 73);
  ASSERT_TRUE(pa.reachable);
  // Every configuration's flag says whether it has any feasible ψ.
  for (int g = 0; g < 8; ++g) EXPECT_EQ(pa.feasible_any[g], !pa.arcs.gc[g].all.empty()) << g;
  const IntervalSet out = complement(pa.arcs.gc[0].all);
  ASSERT_FALSE(out.empty());
  const double bad = 0.5 * (out[0].lo + out[0].hi);
  const PsiAnalysis a = analyze_psi(m, pa, bad, 0, s.k_u_direction, s.priority);
  EXPECT_FALSE(a.figures.within_limits);
  EXPECT_EQ(a.figures.c_tot, 0.0);
  double worst = 1;
  for (double mg : a.figures.margin) worst = std::min(worst, mg);
  EXPECT_LT(worst, 0.0);  // some joint beyond its limit
  const Scene sc = state_scene(m, s, a, 1.5);
  for (size_t i = 0; i < m.visual.parts.size(); ++i) EXPECT_LT(sc.instances[i].material.opacity, 0.99f);
}

TEST(GuiState, LiveFiguresAreTheSweepsNumbers) {
  const GuiModel& m = model();
  GuiState s = start_state();
  const PoseAnalysis pa = analyze_pose(m, target_pose(s), s.k_u_direction, s.priority, 73);
  ASSERT_TRUE(pa.reachable);
  int checked = 0;
  for (int gc = 0; gc < 8; ++gc)
    for (size_t k = 0; k < pa.sweep.psi.size(); k += 6) {
      if (!pa.sweep.gc[gc].within_limits[k]) continue;
      const PsiAnalysis a = analyze_psi(m, pa, pa.sweep.psi[k], gc, s.k_u_direction, s.priority);
      const ConfigurationFigures& f = pa.figures[gc];
      EXPECT_NEAR(a.figures.k_xx, f.k_xx[k], 1e-6 * std::max(1.0, f.k_xx[k]));
      EXPECT_NEAR(a.figures.yoshikawa, f.yoshikawa[k], 1e-9);
      EXPECT_NEAR(a.figures.c_g, f.c_g[k], 1e-9);
      EXPECT_NEAR(a.figures.c_m, f.c_m[k], 1e-9);
      EXPECT_NEAR(a.figures.c_tot, f.c_tot[k], 1e-9);
      EXPECT_LT((a.figures.q - pa.sweep.gc[gc].q[k]).norm(), 1e-12);
      ++checked;
    }
  EXPECT_GT(checked, 10);
}

TEST(GuiState, AnUnreachablePoseSaysWhy) {
  GuiState s = start_state();
  s.position_m = Vec3(2.0, 0, 0.5);
  const PoseAnalysis pa = analyze_pose(model(), target_pose(s), s.k_u_direction, s.priority, 73);
  EXPECT_FALSE(pa.reachable);
  EXPECT_FALSE(pa.why.empty());
}

TEST(GuiState, ViewCameraOrbitsTheTarget) {
  ViewState v;
  v.azimuth_deg = 90;
  v.elevation_deg = 0;
  v.distance_m = 2;
  v.target = Vec3(0.1, 0.2, 0.3);
  const Camera c = view_camera(v);
  EXPECT_LT((c.eye - Vec3(0.1, 2.2, 0.3)).norm(), 1e-12);
  EXPECT_LT((c.target - v.target).norm(), 1e-12);
}
