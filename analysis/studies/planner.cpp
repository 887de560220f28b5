#include "analysis/studies/planner.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <sstream>

namespace swivel {

StepSpeed step_speed(const Robot& robot, const Joints& a, const Joints& b, double ds, double v) {
  double worst = 0;
  int arg = -1;
  for (int i = 0; i < 7; ++i) {
    const double bound = robot.max_speed_rad_s[i] * ds / v;
    const double dq = std::abs(b[i] - a[i]);
    const double r = bound > 0 ? dq / bound : (dq > 1e-12 ? std::numeric_limits<double>::max() : 0.0);
    if (r > worst || arg < 0) {
      worst = r;
      arg = i;
    }
  }
  return {worst, arg};
}

double speed_ratio(const Robot& robot, const Joints& a, const Joints& b, double ds_m, double tool_speed_m_s) {
  return step_speed(robot, a, b, ds_m, tool_speed_m_s).ratio;
}

Plan summarized(Plan plan, PlanObjective objective) {
  const size_t n = plan.steps.size();
  if (n == 0) return plan;
  double sum = 0, worst = std::numeric_limits<double>::infinity();
  for (const auto& s : plan.steps) {
    sum += s.metric;
    worst = std::min(worst, s.metric);
  }
  plan.mean = sum / n;
  double var = 0;
  for (const auto& s : plan.steps) var += (s.metric - plan.mean) * (s.metric - plan.mean);
  plan.stddev = std::sqrt(var / n);
  plan.worst = worst;
  plan.objective = objective == PlanObjective::Sum ? sum : worst;
  return plan;
}

namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// The ψ grid states of every point: validity, metric and q.
struct Lattice {
  int n_psi = 0;
  std::vector<int> gcs;
  // [point][gc slot][ψ index]
  std::vector<std::vector<std::vector<double>>> metric;  // kNone where invalid
  std::vector<std::vector<std::vector<Joints>>> q;
  // Under a feasibility (collisions, conditioning: feasibility.hpp) the
  // states are tested lazily: the programme runs on the joint-limit
  // lattice, the states of its answer are tested, the blocked ones leave
  // the lattice (with the run of blocked neighbours along ψ), and it runs
  // again until its answer is clear. Removing states never raises an
  // optimum, so the first clear answer is the optimum over the clear
  // states — the one a programme testing every state would find, at the
  // cost of testing a few runs of states instead of all of them.
  enum State : std::uint8_t { Untested, Clear, Blocked };
  std::vector<std::vector<std::vector<std::uint8_t>>> state;  // [point][gc slot][ψ], when lazy
  int blocked = 0;  // states removed so far
  double psi(int j) const { return -kPi + j * (2 * kPi / n_psi); }
};

Lattice build_lattice(const Robot& robot, const PathAnalysis& a, const Metric& metric, double resolution) {
  Lattice L;
  L.n_psi = std::max(8, int(std::lround(2 * kPi / resolution)));
  L.gcs = a.configurations;
  const size_t n = a.forms.size(), g = L.gcs.size();
  L.metric.assign(n, std::vector<std::vector<double>>(g, std::vector<double>(L.n_psi, kNone)));
  L.q.assign(n, std::vector<std::vector<Joints>>(g, std::vector<Joints>(L.n_psi, Joints::Zero())));
  const bool lazy = a.feasibility.active();
  if (lazy) L.state.assign(n, std::vector<std::vector<std::uint8_t>>(g, std::vector<std::uint8_t>(L.n_psi, Lattice::Untested)));
  for (size_t k = 0; k < n; ++k)
    for (size_t c = 0; c < g; ++c) {
      const IntervalSet& feasible = a.arcs[k][L.gcs[c]].all;
      for (int j = 0; j < L.n_psi; ++j) {
        const double psi = L.psi(j);
        L.q[k][c][j] = joints_at(robot, a.forms[k], psi, L.gcs[c]).q;
        if (!contains(feasible, psi)) continue;
        if (const auto v = metric_within_limits(robot, a, metric, int(k), L.gcs[c], psi)) L.metric[k][c][j] = *v;
      }
    }
  return L;
}

// Tests the states (k, slot[k], idx[k]) of an answer; each blocked one
// leaves the lattice together with the blocked states next to it along ψ
// (a collision blocks an arc, not a sample). True when all were clear.
bool clear_answer(const Robot& robot, const PathAnalysis& a, Lattice& L, const std::vector<int>& slot,
                  const std::vector<int>& idx) {
  if (L.state.empty()) return true;
  auto test = [&](size_t k, int c, int j) {
    std::uint8_t& st = L.state[k][c][j];
    if (st == Lattice::Untested) st = a.feasibility.admits(robot, L.q[k][c][j]) ? Lattice::Clear : Lattice::Blocked;
    if (st == Lattice::Blocked && L.metric[k][c][j] != kNone) {
      L.metric[k][c][j] = kNone;
      ++L.blocked;
    }
    return st == Lattice::Clear;
  };
  auto block_point = [&](size_t k) {
    for (size_t c = 0; c < L.state[k].size(); ++c)
      for (int j = 0; j < L.n_psi; ++j) {
        L.state[k][c][j] = Lattice::Blocked;
        if (L.metric[k][c][j] != kNone) {
          L.metric[k][c][j] = kNone;
          ++L.blocked;
        }
      }
  };
  bool clear = true;
  for (size_t k = 0; k < slot.size(); ++k) {
    const int c = slot[k], j0 = idx[k];
    if (test(k, c, j0)) continue;
    clear = false;
    // The flange body and the tool do not move with ψ (nor with the
    // configuration): when they collide, every state of the point does.
    if (a.feasibility.collision &&
        a.feasibility.collision->flange_collides(L.q[k][c][j0], a.feasibility.constraints.min_clearance_m)) {
      block_point(k);
      continue;
    }
    for (int dir : {-1, 1})
      for (int j = (j0 + dir + L.n_psi) % L.n_psi; j != j0 && L.metric[k][c][j] != kNone; j = (j + dir + L.n_psi) % L.n_psi)
        if (test(k, c, j)) break;
  }
  return clear;
}

bool within_bounds(const Joints& a, const Joints& b, const Joints& bound) {
  for (int i = 0; i < 7; ++i)
    if (std::abs(b[i] - a[i]) > bound[i] + 1e-12) return false;
  return true;
}

int circular_distance(int a, int b, int n) {
  const int d = std::abs(a - b) % n;
  return std::min(d, n - d);
}

void fill_step_details(const Robot& robot, const Path& path, const Lattice& L, const PlannerSettings& st,
                       std::vector<int> slot, std::vector<int> idx, Plan& plan) {
  plan.steps.clear();
  for (size_t k = 0; k < slot.size(); ++k) {
    PlanStep s;
    s.gc = L.gcs[slot[k]];
    s.psi = L.psi(idx[k]);
    s.q = L.q[k][slot[k]][idx[k]];
    s.metric = L.metric[k][slot[k]][idx[k]];
    if (k > 0) {
      const StepSpeed v = step_speed(robot, plan.steps.back().q, s.q, path.s_m[k] - path.s_m[k - 1], st.tool_speed_m_s);
      s.speed_ratio = v.ratio;
      s.limiting_joint = v.limiting_joint;
      s.speed_binds = s.speed_ratio >= st.binding_ratio;
    }
    // A neighbour outside the joint-limit lattice (not one a collision or a
    // constraint removed) makes this an arc edge.
    const auto beyond_limits = [&](int j) {
      return L.metric[k][slot[k]][j] == kNone && (L.state.empty() || L.state[k][slot[k]][j] != Lattice::Blocked);
    };
    s.at_arc_edge = beyond_limits((idx[k] + 1) % L.n_psi) || beyond_limits((idx[k] + L.n_psi - 1) % L.n_psi);
    plan.steps.push_back(s);
  }
}

std::string describe_point(const Path& path, int k) {
  std::ostringstream os;
  os.precision(4);
  os << "point " << k << " (s = " << path.s_m[k] << " m)";
  return os.str();
}

}  // namespace

namespace {

// The best Σ metric over paths through states with metric ≥ threshold, by
// dynamic programming; false when no path exists (then `stuck` is the first
// point no path reaches). Sources are visited in decreasing value, so the
// first one within the speed bound is the best and the scan stops there
// (ties: the nearest ψ).
struct SumDp {
  std::vector<std::vector<std::vector<int>>> from_slot, from_idx;  // [point][slot][ψ]
  std::vector<std::vector<double>> final_value;                   // [slot][ψ]
  int stuck = -1;
};

bool transition_allowed(const Lattice& L, const PlannerSettings& st, int c0, int c) {
  if (c0 == c) return true;
  if (!st.allow_configuration_change) return false;
  const int diff = L.gcs[c0] ^ L.gcs[c];
  return diff == 1 || diff == 2 || diff == 4;
}

bool sum_dp(const Robot& robot, const Path& path, const Lattice& L, const PlannerSettings& st, double threshold,
            SumDp& out) {
  const int n = int(L.metric.size()), g = int(L.gcs.size()), N = L.n_psi;
  auto usable = [&](int k, int c, int j) { return L.metric[k][c][j] != kNone && L.metric[k][c][j] >= threshold; };
  out.from_slot.assign(n, std::vector<std::vector<int>>(g, std::vector<int>(N, -1)));
  out.from_idx = out.from_slot;
  std::vector<std::vector<double>> V(g, std::vector<double>(N, kNone));
  for (int c = 0; c < g; ++c)
    for (int j = 0; j < N; ++j)
      if (usable(0, c, j)) V[c][j] = L.metric[0][c][j];
  struct Source {
    double v;
    int c, j;
  };
  std::vector<Source> sources;
  for (int k = 1; k < n; ++k) {
    const double ds = path.s_m[k] - path.s_m[k - 1];
    Joints bound;
    for (int i = 0; i < 7; ++i) bound[i] = robot.max_speed_rad_s[i] * ds / st.tool_speed_m_s;
    sources.clear();
    for (int c = 0; c < g; ++c)
      for (int j = 0; j < N; ++j)
        if (V[c][j] != kNone) sources.push_back({V[c][j], c, j});
    std::sort(sources.begin(), sources.end(), [](const Source& a, const Source& b) {
      return a.v > b.v || (a.v == b.v && (a.c < b.c || (a.c == b.c && a.j < b.j)));
    });
    std::vector<std::vector<double>> W(g, std::vector<double>(N, kNone));
    bool reached = false;
    for (int c = 0; c < g; ++c)
      for (int j = 0; j < N; ++j) {
        if (!usable(k, c, j)) continue;
        const Joints& qt = L.q[k][c][j];
        int best = -1;
        for (size_t s = 0; s < sources.size(); ++s) {
          const Source& src = sources[s];
          if (best >= 0 && src.v < sources[best].v) break;
          if (!transition_allowed(L, st, src.c, c)) continue;
          if (!within_bounds(L.q[k - 1][src.c][src.j], qt, bound)) continue;
          if (best < 0 || circular_distance(src.j, j, N) < circular_distance(sources[best].j, j, N)) best = int(s);
        }
        if (best < 0) continue;
        W[c][j] = sources[best].v + L.metric[k][c][j];
        out.from_slot[k][c][j] = sources[best].c;
        out.from_idx[k][c][j] = sources[best].j;
        reached = true;
      }
    if (!reached) {
      out.stuck = k;
      return false;
    }
    V = std::move(W);
  }
  out.final_value = std::move(V);
  return true;
}

std::string speed_failure(const Robot& robot, const Path& path, const Lattice& L, const PlannerSettings& st, int k) {
  // The least demanding move between feasible states of points k−1 and k.
  const int g = int(L.gcs.size()), N = L.n_psi;
  const double ds = path.s_m[k] - path.s_m[k - 1];
  double least = std::numeric_limits<double>::infinity();
  int joint = -1;
  for (int c0 = 0; c0 < g; ++c0)
    for (int j0 = 0; j0 < N; ++j0) {
      if (L.metric[k - 1][c0][j0] == kNone) continue;
      for (int c = 0; c < g; ++c) {
        if (!transition_allowed(L, st, c0, c)) continue;
        for (int j = 0; j < N; ++j) {
          if (L.metric[k][c][j] == kNone) continue;
          const StepSpeed v = step_speed(robot, L.q[k - 1][c0][j0], L.q[k][c][j], ds, st.tool_speed_m_s);
          if (v.ratio < least) {
            least = v.ratio;
            joint = v.limiting_joint;
          }
        }
      }
    }
  std::ostringstream os;
  os.precision(3);
  os << "the joint-speed limits allow no move from " << describe_point(path, k - 1) << " to " << describe_point(path, k);
  if (joint >= 0) os << ": the least demanding move needs joint " << joint + 1 << " at " << least << "x its speed limit";
  return os.str();
}

}  // namespace

namespace {

// The programme's answer on the lattice as it stands: the state of every
// point (slot = configuration, idx = ψ), or false with why.
bool best_answer(const Robot& robot, const Path& path, const Lattice& L, const PlannerSettings& st, std::vector<int>& slot,
                 std::vector<int>& idx, std::string& why) {
  const int n = int(L.metric.size()), g = int(L.gcs.size()), N = L.n_psi;
  for (int k = 0; k < n; ++k) {
    bool any = false;
    for (int c = 0; c < g && !any; ++c)
      for (int j = 0; j < N && !any; ++j) any = L.metric[k][c][j] != kNone;
    if (!any) {
      why = describe_point(path, k) + (L.blocked > 0 ? ": no psi within the joint limits is clear of collisions and the constraints"
                                                     : ": no psi keeps the joints within their limits in the allowed configurations");
      return false;
    }
  }
  SumDp dp;
  if (!sum_dp(robot, path, L, st, kNone, dp)) {
    why = speed_failure(robot, path, L, st, dp.stuck);
    return false;
  }
  if (st.objective == PlanObjective::Worst) {
    // Maximise the worst point first: the largest threshold t for which a
    // path through states with metric ≥ t exists (bisection over the
    // metric values), then the best Σ among those paths.
    std::vector<double> values;
    for (const auto& point : L.metric)
      for (const auto& row : point)
        for (double v : row)
          if (v != kNone) values.push_back(v);
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    size_t lo = 0, hi = values.size() - 1;  // values[lo] is feasible (any path's min is ≥ the smallest value)
    while (lo < hi) {
      const size_t mid = (lo + hi + 1) / 2;
      SumDp trial;
      if (sum_dp(robot, path, L, st, values[mid], trial))
        lo = mid;
      else
        hi = mid - 1;
    }
    sum_dp(robot, path, L, st, values[lo], dp);
  }
  // The best final state, then back along the pointers.
  int bc = -1, bj = -1;
  for (int c = 0; c < g; ++c)
    for (int j = 0; j < N; ++j)
      if (dp.final_value[c][j] != kNone && (bc < 0 || dp.final_value[c][j] > dp.final_value[bc][bj])) {
        bc = c;
        bj = j;
      }
  for (int k = n - 1; k >= 0; --k) {
    slot[k] = bc;
    idx[k] = bj;
    if (k > 0) {
      const int pc = dp.from_slot[k][bc][bj], pj = dp.from_idx[k][bc][bj];
      bc = pc;
      bj = pj;
    }
  }
  return true;
}

}  // namespace

Plan plan_path(const Robot& robot, const Path& path, const PathAnalysis& a, const Metric& metric,
               const PlannerSettings& st) {
  Plan plan;
  if (!a.reachable()) {
    plan.why = describe_point(path, a.first_unreachable) + " is out of reach";
    return plan;
  }
  Lattice L = build_lattice(robot, a, metric, st.resolution_rad);
  const int n = int(a.forms.size());
  std::vector<int> slot(n), idx(n);
  while (true) {
    if (!best_answer(robot, path, L, st, slot, idx, plan.why)) {
      if (L.blocked > 0 && plan.why.find("clear of collisions") == std::string::npos)
        plan.why += " (" + std::to_string(L.blocked) + " states within the joint limits blocked by collisions or the constraints)";
      return plan;
    }
    if (clear_answer(robot, a, L, slot, idx)) break;
  }
  plan.found = true;
  fill_step_details(robot, path, L, st, slot, idx, plan);
  return summarized(std::move(plan), st.objective);
}



Plan best_constant_psi(const Robot& robot, const Path& path, const PathAnalysis& a, const Metric& metric,
                       const PlannerSettings& st) {
  Plan best;
  if (!a.reachable()) {
    best.why = describe_point(path, a.first_unreachable) + " is out of reach";
    return best;
  }
  Lattice L = build_lattice(robot, a, metric, st.resolution_rad);
  const int n = int(a.forms.size());
  // Every constant ψ within the limits at every point, best first; under a
  // feasibility the first whose states are all clear (lazily, as plan_path).
  std::vector<Plan> candidates;
  for (size_t c = 0; c < L.gcs.size(); ++c)
    for (int j = 0; j < L.n_psi; ++j) {
      bool ok = true;
      for (int k = 0; k < n && ok; ++k) ok = L.metric[k][c][j] != kNone;
      if (!ok) continue;
      Plan p;
      p.found = true;
      fill_step_details(robot, path, L, st, std::vector<int>(n, int(c)), std::vector<int>(n, j), p);
      candidates.push_back(summarized(std::move(p), st.objective));
    }
  // Stable: among equal objectives the first in (configuration, ψ) order, as before.
  std::stable_sort(candidates.begin(), candidates.end(), [](const Plan& x, const Plan& y) { return x.objective > y.objective; });
  for (const Plan& p : candidates) {
    const int c = int(std::find(L.gcs.begin(), L.gcs.end(), p.steps.front().gc) - L.gcs.begin());
    const int j = int(std::lround((p.steps.front().psi + kPi) / (2 * kPi / L.n_psi))) % L.n_psi;
    if (clear_answer(robot, a, L, std::vector<int>(n, c), std::vector<int>(n, j))) return p;
  }
  best.why = L.blocked > 0 ? "no constant psi is clear of collisions and the constraints along the whole path"
                           : "no constant psi is feasible along the whole path";
  return best;
}

}  // namespace swivel
