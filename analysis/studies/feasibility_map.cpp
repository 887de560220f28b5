#include "analysis/studies/feasibility_map.hpp"

#include "analysis/redundancy/arcs.hpp"
#include "analysis/core/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace swivel {

bool inside_sphere_shell(const Robot& robot, const Vec3& p) {
  const double r2 = (p - Vec3(0, 0, robot.d_bs_m)).squaredNorm();
  const double outer = robot.d_se_m + robot.d_ew_m;
  return r2 > robot.d_se_m * robot.d_se_m && r2 <= outer * outer;
}

namespace {

// A band as an interval set (split at ±π when it wraps).
IntervalSet band_set(const Interval& b) {
  if (b.lo <= b.hi) return {b};
  return normalized({{-kPi, b.hi}, {b.lo, kPi}});
}

bool covers(const IntervalSet& s, const IntervalSet& band) { return measure(intersect(s, band)) >= measure(band) - 1e-12; }

constexpr double kSampleStep = kPi / 180;  // the maps' ψ grid under an environment or constraints

// The ψ samples of a set: each interval's midpoint first (the likeliest to
// be clear), then the 1° grid points inside it.
std::vector<double> samples_of(const IntervalSet& set) {
  std::vector<double> out;
  for (const Interval& iv : set) out.push_back(0.5 * (iv.lo + iv.hi));
  for (const Interval& iv : set)
    for (double psi = std::ceil(iv.lo / kSampleStep) * kSampleStep; psi <= iv.hi; psi += kSampleStep) out.push_back(psi);
  return out;
}

// The states of one placed path and one configuration, tested exactly.
struct PlacedStates {
  const Robot& robot;
  const Feasibility& feasibility;
  const std::vector<SwivelForms>& forms;
  int gc;
  // None when the state at (k, ψ) is admitted; `seen` keeps the weightiest
  // cause met (Collision over Constraint).
  Blocked test(size_t k, double psi, Blocked& seen) const {
    const IkSolution s = joints_at(robot, forms[k], psi, gc);
    if (!s.within_limits) return Blocked::Constraint;  // a sample rounded out of its arc: no cause
    const Blocked b = feasibility.test(robot, s.q);
    if (b != Blocked::None) seen = std::max(seen, b);
    return b;
  }
  // Some sampled ψ of `arcs` admitted at point k.
  bool some(size_t k, const IntervalSet& arcs, Blocked& seen) const {
    for (double psi : samples_of(arcs))
      if (test(k, psi, seen) == Blocked::None) return true;
    return false;
  }
  // ψ admitted at every point.
  bool everywhere(double psi, Blocked& seen) const {
    for (size_t k = 0; k < forms.size(); ++k)
      if (test(k, psi, seen) != Blocked::None) return false;
    return true;
  }
};

Cell blocked_cell(Blocked seen) {
  return seen == Blocked::Collision ? Cell::Collision : seen == Blocked::Constraint ? Cell::Constraint : Cell::JointLimits;
}

}  // namespace

const char* cell_name(Cell c) {
  switch (c) {
    case Cell::Feasible: return "feasible";
    case Cell::OutsideWorkspace: return "outside_workspace";
    case Cell::JointLimits: return "joint_limits";
    case Cell::Collision: return "collision";
    case Cell::Constraint: return "constraint";
  }
  return "";
}

FeasibilityMaps feasibility_maps(const Robot& robot, const Path& path, const std::vector<int>& configurations,
                                 PsiReference ref, const Grid& grid, const std::vector<double>& psi,
                                 const std::vector<Interval>& bands, const std::function<void(int, int)>& progress,
                                 const ParallelOptions& parallel, const Feasibility& feasibility) {
  FeasibilityMaps m;
  m.grid = grid;
  m.psi = psi;
  m.bands = bands;
  const int cells = grid.cells();
  m.at_psi.assign(psi.size(), std::vector<Cell>(cells, Cell::OutsideWorkspace));
  m.band.assign(bands.size(), std::vector<Cell>(cells, Cell::OutsideWorkspace));
  m.some_psi.assign(cells, Cell::OutsideWorkspace);
  m.constant_psi.assign(cells, Cell::OutsideWorkspace);
  m.shell_outside.assign(cells, 0);
  m.reach_outside.assign(cells, 0);
  std::vector<IntervalSet> band_sets;
  for (const auto& b : bands) band_sets.push_back(band_set(b));

  parallel_for(cells, [&](int cell) {
    const int i = cell % grid.nx, j = cell / grid.nx;
    const Path placed = placed_at(path, grid.x(i), grid.z(j));
    // The cell's obstacles attached to the path move with it.
    const Feasibility feas =
        feasibility.active() ? feasibility.placed(path_motion(path, placed)) : feasibility;
    bool shell_out = false, reach_out = false;
    for (const Pose& p : placed.poses) shell_out = shell_out || !inside_sphere_shell(robot, p.p);
    // Per configuration: ∩ over points of the feasible set, and whether
    // every point has a feasible ψ.
    std::vector<IntervalSet> common(configurations.size(), full_circle());
    std::vector<bool> every_point(configurations.size(), true);
    std::vector<SwivelForms> forms;
    std::vector<std::vector<IntervalSet>> arcs(configurations.size());  // [c][point], kept under a feasibility
    for (const Pose& p : placed.poses) {
      const SwivelForms f = swivel_forms(robot, p, ref);
      if (f.reach != Reach::Ok) {
        reach_out = true;
        break;
      }
      if (feasibility.active()) forms.push_back(f);
      for (size_t c = 0; c < configurations.size(); ++c) {
        if (!every_point[c] && common[c].empty()) continue;
        const IntervalSet all = configuration_arcs(robot, f, configurations[c]).all;
        every_point[c] = every_point[c] && !all.empty();
        common[c] = intersect(common[c], all);
        if (feasibility.active()) arcs[c].push_back(all);
      }
    }
    m.shell_outside[cell] = shell_out;
    m.reach_outside[cell] = reach_out;
    if (reach_out) return;  // every map: outside the workspace
    auto verdict = [](bool ok) { return ok ? Cell::Feasible : Cell::JointLimits; };
    bool some = false, constant = false;
    for (size_t c = 0; c < configurations.size(); ++c) {
      some = some || every_point[c];
      constant = constant || !common[c].empty();
    }
    m.some_psi[cell] = verdict(some);
    m.constant_psi[cell] = verdict(constant);
    for (size_t k = 0; k < psi.size(); ++k) {
      bool ok = false;
      for (const auto& s : common) ok = ok || contains(s, psi[k]);
      m.at_psi[k][cell] = verdict(ok);
    }
    for (size_t b = 0; b < band_sets.size(); ++b) {
      bool ok = false;
      for (const auto& s : common) ok = ok || covers(s, band_sets[b]);
      m.band[b][cell] = verdict(ok);
    }
    if (!feasibility.active()) return;
    // Within the limits, the states themselves: a verdict of the limits
    // stays, a feasible one may turn into Collision or Constraint.
    if (feas.collision) {
      // The flange body and the tool do not move with ψ nor with the
      // configuration: where they collide at some point, every ψ does.
      bool flange = false;
      for (size_t k = 0; k < forms.size() && !flange; ++k) {
        const IkSolution s = joints_at(robot, forms[k], 0.0, configurations.front());
        flange = feas.collision->flange_collides(s.q, feas.constraints.min_clearance_m);
      }
      if (flange) {
        auto block = [](Cell& c) {
          if (c == Cell::Feasible) c = Cell::Collision;
        };
        block(m.some_psi[cell]);
        block(m.constant_psi[cell]);
        for (auto& map : m.at_psi) block(map[cell]);
        for (auto& map : m.band) block(map[cell]);
        return;
      }
    }
    auto states = [&](size_t c) { return PlacedStates{robot, feas, forms, configurations[c]}; };
    if (some) {
      Blocked seen = Blocked::None;
      bool ok = false;
      for (size_t c = 0; c < configurations.size() && !ok; ++c) {
        if (!every_point[c]) continue;
        const PlacedStates st = states(c);
        bool all = true;
        for (size_t k = 0; k < forms.size() && all; ++k) all = st.some(k, arcs[c][k], seen);
        ok = all;
      }
      if (!ok) m.some_psi[cell] = blocked_cell(seen);
    }
    auto along = [&](const std::vector<double>& candidates, size_t c, Blocked& seen) {
      const PlacedStates st = states(c);
      for (double p : candidates)
        if (st.everywhere(p, seen)) return true;
      return false;
    };
    if (constant) {
      Blocked seen = Blocked::None;
      bool ok = false;
      for (size_t c = 0; c < configurations.size() && !ok; ++c)
        if (!common[c].empty()) ok = along(samples_of(common[c]), c, seen);
      if (!ok) m.constant_psi[cell] = blocked_cell(seen);
    }
    for (size_t k = 0; k < psi.size(); ++k) {
      if (m.at_psi[k][cell] != Cell::Feasible) continue;
      Blocked seen = Blocked::None;
      bool ok = false;
      for (size_t c = 0; c < configurations.size() && !ok; ++c)
        if (contains(common[c], psi[k])) ok = along({psi[k]}, c, seen);
      if (!ok) m.at_psi[k][cell] = blocked_cell(seen);
    }
    for (size_t b = 0; b < band_sets.size(); ++b) {
      if (m.band[b][cell] != Cell::Feasible) continue;
      Blocked seen = Blocked::None;
      bool ok = false;
      for (size_t c = 0; c < configurations.size() && !ok; ++c) {
        if (!covers(common[c], band_sets[b])) continue;
        const PlacedStates st = states(c);
        bool all = true;
        for (double p : samples_of(band_sets[b])) all = all && st.everywhere(p, seen);
        ok = all;
      }
      if (!ok) m.band[b][cell] = blocked_cell(seen);
    }
  }, progress, parallel);
  for (int c = 0; c < cells; ++c) m.shell_reach_disagreements += m.shell_outside[c] != m.reach_outside[c];
  return m;
}

}  // namespace swivel
