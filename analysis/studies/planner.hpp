// The sequence of (configuration, ψ) along a path that maximises the metric
// under the joint limits and the joint-speed limits (seed 001 §4.5).
//
// Seed 001 eq. (4.18) writes the allowed joint rotation between two path
// points as joint speed / time, and (4.20) as ω·v/L; both invert the time
// term. Moving a distance Δs at tool speed v takes Δt = Δs / v, in which
// joint i can turn at most
//   |Δq_i| ≤ ω_i,max · Δt = ω_i,max · Δs / v,
// the constraint used here (docs/studies.md).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "analysis/studies/path_analysis.hpp"

namespace swivel {

// Sum: maximise Σ metric over the path. Worst: maximise the worst point's
// metric, and among the plans that reach it, Σ metric.
enum class PlanObjective { Sum, Worst };

struct PlannerSettings {
  double resolution_rad = 0.5 * kPi / 180;  // ψ grid of the dynamic programme
  PlanObjective objective = PlanObjective::Sum;
  // Allow a change of configuration between consecutive points: only
  // between configurations one sign apart (q2, q4 or q6 passes 0) and only
  // when the step meets the same joint-speed bound — i.e. where the arm
  // can really pass. Off by default: a change needs the arm at a
  // singularity (q2, q4 or q6 = 0).
  bool allow_configuration_change = false;
  double tool_speed_m_s = 0.05;
  double binding_ratio = 0.95;  // a step "binds" at ≥ 95 % of a joint's speed bound
};

struct PlanStep {
  int gc = 0;
  double psi = 0;
  Joints q = Joints::Zero();
  double metric = 0;
  // From the previous point (0 at the first): max_i |Δq_i| / (ω_i Δs / v),
  // the joint reaching it, and whether it binds.
  double speed_ratio = 0;
  int limiting_joint = -1;
  bool speed_binds = false;
  // ψ lies within one grid step of its feasible arc's end: the joint
  // limits bind.
  bool at_arc_edge = false;
  // The clearance of q to the study's cell (issue 15), m, and the pair that
  // sets it ("link_6 - wall"): filled once by fill_clearance()
  // (plan_clearance.hpp) for the plans a study with a cell shows; +inf and
  // "" before that, and where no pair is checked.
  double clearance_m = std::numeric_limits<double>::infinity();
  std::string closest_pair;
};

struct Plan {
  bool found = false;
  std::string why;  // when !found
  std::vector<PlanStep> steps;
  double objective = 0;  // Σ metric (Sum) or min metric (Worst)
  double mean = 0, stddev = 0, worst = 0;
  bool has_clearance = false;  // fill_clearance() filled the steps' clearance
};

// The speed of one step between consecutive joint vectors, ds_m apart on
// the path at the tool speed: ratio = max_i |Δq_i| / bound_i with
// bound_i = ω_i Δs / v, and the joint i reaching it.
struct StepSpeed {
  double ratio = 0;
  int limiting_joint = -1;
};
StepSpeed step_speed(const Robot& robot, const Joints& a, const Joints& b, double ds_m, double tool_speed_m_s);
// step_speed(...).ratio.
double speed_ratio(const Robot& robot, const Joints& a, const Joints& b, double ds_m, double tool_speed_m_s);

Plan plan_path(const Robot& robot, const Path& path, const PathAnalysis& a, const Metric& metric,
               const PlannerSettings& settings);

// The best single (configuration, ψ) of the ψ grid kept along the whole
// path, as a Plan (speed ratios filled; a constant ψ may still break them).
Plan best_constant_psi(const Robot& robot, const Path& path, const PathAnalysis& a, const Metric& metric,
                       const PlannerSettings& settings);

// The plan with the summary statistics of its steps' metric filled in
// (objective, mean, stddev, worst).
Plan summarized(Plan plan, PlanObjective objective);

}  // namespace swivel
