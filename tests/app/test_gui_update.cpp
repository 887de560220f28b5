// The explorer's "recompute only what changed" (app/gui/gui_update.hpp):
// each stage is recomputed exactly when one of its inputs changed, and
// what the cache holds after any sequence of changes is what a fresh
// computation of the same state gives.
#include <gtest/gtest.h>

#include <random>

#include "analysis/io/robot_file.hpp"
#include "app/gui/gui_update.hpp"
#include "meshes/builtin_iiwa.hpp"

using namespace swivel;
using namespace swivel::gui;

namespace {

constexpr int kW = 320, kH = 240;

const GuiModel& model() {
  static const GuiModel m = [] {
    const Robot r = load_robot("iiwa7");
    return make_model(r, builtin_iiwa_visual(r, {0.02}));
  }();
  return m;
}

GuiState start_state() {
  GuiState s;  // flange at (0.5, 0, 0.5) pointing down: reachable
  s.psi = 0.3;
  s.gc = 0;
  return s;
}

// Two scenes are the same picture: the same instances (mesh, transform,
// material) and camera.
void expect_same_scene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (size_t i = 0; i < a.instances.size(); ++i) {
    EXPECT_EQ(a.instances[i].mesh->triangle_count(), b.instances[i].mesh->triangle_count()) << i;
    EXPECT_TRUE(a.instances[i].transform.matrix() == b.instances[i].transform.matrix()) << i;
    EXPECT_TRUE(a.instances[i].material.color == b.instances[i].material.color) << i;
    EXPECT_EQ(a.instances[i].material.opacity, b.instances[i].material.opacity) << i;
  }
  EXPECT_EQ(a.camera.eye, b.camera.eye);
  EXPECT_EQ(a.camera.target, b.camera.target);
}

// The cache holds what a computation from nothing gives for state s.
void expect_fresh(const GuiState& s, const ViewCache& c) {
  const ViewUpdate f = update_view(model(), s, kW, kH, ViewCache{});
  ASSERT_EQ(c.has_pose(), f.cache.has_pose());
  EXPECT_EQ(c.pose.reachable, f.cache.pose.reachable);
  EXPECT_EQ(c.pose.forms.wrist, f.cache.pose.forms.wrist);
  EXPECT_EQ(c.pose.toward, f.cache.pose.toward);
  ASSERT_EQ(c.has_psi(), f.cache.has_psi());
  ASSERT_EQ(c.has_scene(), f.cache.has_scene());
  if (!c.has_psi()) return;
  EXPECT_EQ(c.psi.psi, f.cache.psi.psi);
  EXPECT_EQ(c.psi.gc, f.cache.psi.gc);
  EXPECT_EQ(c.psi.figures.q, f.cache.psi.figures.q);
  EXPECT_EQ(c.psi.figures.c_tot, f.cache.psi.figures.c_tot);
  EXPECT_EQ(c.psi.figures.k_u, f.cache.psi.figures.k_u);
  expect_same_scene(c.scene, f.cache.scene);
}

}  // namespace

TEST(GuiUpdate, TheFirstUpdateComputesEveryStageAndARepeatNone) {
  const GuiState s = start_state();
  ViewUpdate u = update_view(model(), s, kW, kH, ViewCache{});
  EXPECT_TRUE(u.recomputed.pose);
  EXPECT_TRUE(u.recomputed.psi);
  EXPECT_TRUE(u.recomputed.scene);
  ASSERT_TRUE(u.cache.has_scene());
  const Joints q = u.cache.psi.figures.q;
  u = update_view(model(), s, kW, kH, std::move(u.cache));
  EXPECT_FALSE(u.recomputed.pose);
  EXPECT_FALSE(u.recomputed.psi);
  EXPECT_FALSE(u.recomputed.scene);
  EXPECT_EQ(u.cache.psi.figures.q, q);
  expect_fresh(s, u.cache);
}

TEST(GuiUpdate, EachInputRecomputesItsStageAndTheOnesAfterIt) {
  struct Case {
    const char* what;
    void (*change)(GuiState&);
    bool pose, psi;  // the scene follows every change here
  };
  const Case cases[] = {
      {"position", [](GuiState& s) { s.position_m.x() += 0.01; }, true, true},
      {"rpy", [](GuiState& s) { s.rpy_rad.z() += 0.05; }, true, true},
      {"k_u direction", [](GuiState& s) { s.k_u_direction = Vec3::UnitY(); }, true, true},
      {"priority", [](GuiState& s) { s.priority = 0.8; }, true, true},
      {"psi", [](GuiState& s) { s.psi += 0.1; }, false, true},
      {"gc", [](GuiState& s) { s.gc = 1; }, false, true},
      {"azimuth", [](GuiState& s) { s.view.azimuth_deg += 5; }, false, false},
      {"view target", [](GuiState& s) { s.view.target.z() += 0.1; }, false, false},
      {"fov", [](GuiState& s) { s.view.fov_y_deg = 40; }, false, false},
      {"toggle arcs", [](GuiState& s) { s.overlays.arcs = !s.overlays.arcs; }, false, false},
      {"toggle path arcs", [](GuiState& s) { s.overlays.path_arcs = !s.overlays.path_arcs; }, false, false},
      {"toggle environment", [](GuiState& s) { s.overlays.environment = !s.overlays.environment; }, false, false},
      {"shadows", [](GuiState& s) { s.shadows = !s.shadows; }, false, false},
      {"full detail", [](GuiState& s) { s.full_detail = !s.full_detail; }, false, false},
  };
  for (const Case& c : cases) {
    GuiState s = start_state();
    ViewUpdate u = update_view(model(), s, kW, kH, ViewCache{});
    c.change(s);
    u = update_view(model(), s, kW, kH, std::move(u.cache));
    EXPECT_EQ(u.recomputed.pose, c.pose) << c.what;
    EXPECT_EQ(u.recomputed.psi, c.psi) << c.what;
    EXPECT_TRUE(u.recomputed.scene) << c.what;
    expect_fresh(s, u.cache);
  }
  // The view's size: only the scene (its aspect).
  GuiState s = start_state();
  ViewUpdate u = update_view(model(), s, kW, kH, ViewCache{});
  u = update_view(model(), s, kW + 10, kH, std::move(u.cache));
  EXPECT_FALSE(u.recomputed.pose);
  EXPECT_FALSE(u.recomputed.psi);
  EXPECT_TRUE(u.recomputed.scene);
}

TEST(GuiUpdate, AnUnreachablePoseHasNoPsiAnalysisNorSceneUntilReachableAgain) {
  GuiState s = start_state();
  ViewUpdate u = update_view(model(), s, kW, kH, ViewCache{});
  ASSERT_TRUE(u.cache.has_scene());
  s.position_m = Vec3(3.0, 0, 0.5);  // beyond the reach
  u = update_view(model(), s, kW, kH, std::move(u.cache));
  EXPECT_TRUE(u.recomputed.pose);
  EXPECT_FALSE(u.cache.pose.reachable);
  EXPECT_FALSE(u.cache.pose.why.empty());
  EXPECT_FALSE(u.cache.has_psi());
  EXPECT_FALSE(u.cache.has_scene());
  s.psi += 0.2;  // nothing to recompute at an unreachable pose
  u = update_view(model(), s, kW, kH, std::move(u.cache));
  EXPECT_FALSE(u.recomputed.pose);
  EXPECT_FALSE(u.recomputed.psi);
  EXPECT_FALSE(u.recomputed.scene);
  s.position_m = start_state().position_m;
  u = update_view(model(), s, kW, kH, std::move(u.cache));
  EXPECT_TRUE(u.recomputed.pose);
  EXPECT_TRUE(u.recomputed.psi);
  EXPECT_TRUE(u.recomputed.scene);
  expect_fresh(s, u.cache);
}

TEST(GuiUpdate, AfterRandomChangesTheCacheIsAFreshComputation) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> U(-1, 1);
  GuiState s = start_state();
  ViewCache c;
  for (int step = 0; step < 40; ++step) {
    switch (rng() % 6) {
      case 0: s.psi = kPi * U(rng); break;
      case 1: s.gc = int(rng() % 8); break;
      case 2: s.position_m = Vec3(0.5 + 0.1 * U(rng), 0.1 * U(rng), 0.5 + 0.1 * U(rng)); break;
      case 3: s.view.azimuth_deg = 180 * U(rng); break;
      case 4: s.overlays.compliance = !s.overlays.compliance; break;
      default: break;  // no change
    }
    c = update_view(model(), s, kW, kH, std::move(c)).cache;
    if (step % 8 == 7) expect_fresh(s, c);
  }
  expect_fresh(s, c);
}
