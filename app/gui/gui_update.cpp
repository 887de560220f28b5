#include "app/gui/gui_update.hpp"

#include <tuple>
#include <utility>

namespace swivel::gui {

bool PoseKey::operator==(const PoseKey& o) const {
  return target.p == o.target.p && target.R == o.target.R && k_u_direction == o.k_u_direction &&
         priority == o.priority;
}

PoseKey pose_key(const GuiState& s) { return {target_pose(s), s.k_u_direction, s.priority}; }

PsiKey psi_key(const GuiState& s) { return {s.psi, s.gc}; }

bool SceneKey::operator==(const SceneKey& o) const {
  const auto t = [](const OverlayToggles& a) {
    return std::make_tuple(a.elbow, a.arcs, a.manipulability, a.compliance, a.path, a.axes, a.floor, a.path_arcs,
                           a.environment);
  };
  return t(overlays) == t(o.overlays) && view.azimuth_deg == o.view.azimuth_deg &&
         view.elevation_deg == o.view.elevation_deg && view.distance_m == o.view.distance_m &&
         view.target == o.view.target && view.fov_y_deg == o.view.fov_y_deg && width == o.width &&
         height == o.height && shadows == o.shadows && full_detail == o.full_detail;
}

SceneKey scene_key(const GuiState& s, int view_w, int view_h) {
  return {s.overlays, s.view, view_w, view_h, s.shadows, s.full_detail};
}

ViewUpdate update_pose(const GuiModel& m, const GuiState& s, ViewCache c, bool with_collisions) {
  ViewUpdate u;
  const PoseKey key = pose_key(s);
  if (!c.pose_key || !(*c.pose_key == key)) {
    c.pose = analyze_pose(m, key.target, key.k_u_direction, key.priority, 361, with_collisions);
    c.pose_key = key;
    c.psi_key.reset();
    c.scene_key.reset();
    u.recomputed.pose = true;
  }
  u.cache = std::move(c);
  return u;
}

ViewUpdate update_psi_scene(const GuiModel& m, const GuiState& s, int view_w, int view_h, ViewCache c) {
  ViewUpdate u;
  if (!c.pose.reachable) {
    c.psi_key.reset();
    c.scene_key.reset();
    u.cache = std::move(c);
    return u;
  }
  const PsiKey pk = psi_key(s);
  if (!c.psi_key || !(*c.psi_key == pk)) {
    c.psi = analyze_psi(m, c.pose, pk.psi, pk.gc, s.k_u_direction, s.priority);
    c.psi_key = pk;
    c.scene_key.reset();
    u.recomputed.psi = true;
  }
  const SceneKey sk = scene_key(s, view_w, view_h);
  if (!c.scene_key || !(*c.scene_key == sk)) {
    c.scene = state_scene(m, s, c.psi, double(view_w) / view_h);
    c.scene_key = sk;
    u.recomputed.scene = true;
  }
  u.cache = std::move(c);
  return u;
}

ViewUpdate update_view(const GuiModel& m, const GuiState& s, int view_w, int view_h, ViewCache previous) {
  ViewUpdate a = update_pose(m, s, std::move(previous));
  ViewUpdate b = update_psi_scene(m, s, view_w, view_h, std::move(a.cache));
  b.recomputed.pose = a.recomputed.pose;
  return b;
}

}  // namespace swivel::gui
