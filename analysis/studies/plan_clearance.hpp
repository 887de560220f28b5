// The clearance of a plan's states to a study's cell (issue 15). A
// distance query (ArmCollision::clearance, FCL) costs about a millisecond,
// so the study computes it once per step of the plans it shows and every
// output reads it from the steps: the plan tables, summary.json, the
// report's text and its clearance chart.
#pragma once

#include <limits>
#include <string>

#include "analysis/studies/feasibility.hpp"
#include "analysis/studies/planner.hpp"

namespace swivel {

// Every step's clearance_m and closest_pair from `cell` at its q; sets
// plan.has_clearance.
void fill_clearance(Plan& plan, const ArmCollision& cell);

// The plan's smallest clearance and its pair, at the first step that
// reaches it; step −1 (and +inf, "") when no step has a finite clearance.
struct SmallestClearance {
  int step = -1;
  double clearance_m = std::numeric_limits<double>::infinity();
  std::string pair;
};
SmallestClearance smallest_clearance(const Plan& plan);

}  // namespace swivel
