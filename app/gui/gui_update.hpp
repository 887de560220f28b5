// The explorer's "recompute only what changed" (issue 16), a pure function
// of (model, state) and the previous frame's results: each stage of
//   GuiState → PoseAnalysis → PsiAnalysis → Scene   (app/gui/gui_state.hpp)
// is recomputed only when one of its inputs changed, and the result says
// which were. No window or GL context: tests/app/test_gui_update.cpp drives it.
#pragma once

#include <optional>

#include "app/gui/gui_state.hpp"

namespace swivel::gui {

// What the pose analysis depends on besides the model.
struct PoseKey {
  Pose target;
  Vec3 k_u_direction = Vec3::UnitX();
  double priority = 0.5;
  bool operator==(const PoseKey& o) const;
};
PoseKey pose_key(const GuiState& s);

// What the ψ analysis depends on besides the pose analysis.
struct PsiKey {
  double psi = 0;
  int gc = 0;
  bool operator==(const PsiKey& o) const { return psi == o.psi && gc == o.gc; }
};
PsiKey psi_key(const GuiState& s);

// What the 3D view depends on besides the analysis: the toggles, the view
// and its size in pixels, and the drawing options (shadows, full detail).
struct SceneKey {
  OverlayToggles overlays;
  ViewState view;
  int width = 0, height = 0;
  bool shadows = true;
  bool full_detail = false;
  bool operator==(const SceneKey& o) const;
};
SceneKey scene_key(const GuiState& s, int view_w, int view_h);

// One frame's results with the inputs they were computed from (empty: not
// computed). psi and scene exist only for a reachable pose.
struct ViewCache {
  std::optional<PoseKey> pose_key;
  PoseAnalysis pose;
  std::optional<PsiKey> psi_key;
  PsiAnalysis psi;
  std::optional<SceneKey> scene_key;
  Scene scene;
  bool has_pose() const { return pose_key.has_value(); }
  bool has_psi() const { return psi_key.has_value(); }
  bool has_scene() const { return scene_key.has_value(); }
};

// Which stages an update recomputed.
struct Recomputed {
  bool pose = false, psi = false, scene = false;
};
struct ViewUpdate {
  ViewCache cache;
  Recomputed recomputed;
};

// The pose analysis of the state (analyze_pose), kept from `previous` when
// its PoseKey is the same; a new one drops the ψ analysis and the scene.
// Without `with_collisions` a new pose comes without its free arcs (the
// window attaches them when its worker has them: attach_free_arcs).
ViewUpdate update_pose(const GuiModel& m, const GuiState& s, ViewCache previous, bool with_collisions = true);
// Then, for a reachable pose: the ψ analysis (analyze_psi) when the PsiKey
// changed or there is none, and the scene (state_scene, at the view's
// aspect) when either changed or the SceneKey did. `previous` must be
// update_pose()'s cache for the same state.
ViewUpdate update_psi_scene(const GuiModel& m, const GuiState& s, int view_w, int view_h, ViewCache previous);
// Both steps.
ViewUpdate update_view(const GuiModel& m, const GuiState& s, int view_w, int view_h, ViewCache previous);

}  // namespace swivel::gui
