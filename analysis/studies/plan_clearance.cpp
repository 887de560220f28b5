#include "analysis/studies/plan_clearance.hpp"

namespace swivel {

void fill_clearance(Plan& plan, const ArmCollision& cell) {
  for (PlanStep& s : plan.steps) {
    s.closest_pair.clear();
    s.clearance_m = cell.clearance(s.q, &s.closest_pair);
  }
  plan.has_clearance = true;
}

SmallestClearance smallest_clearance(const Plan& plan) {
  SmallestClearance out;
  for (size_t k = 0; k < plan.steps.size(); ++k)
    if (plan.steps[k].clearance_m < out.clearance_m) {
      out.step = int(k);
      out.clearance_m = plan.steps[k].clearance_m;
      out.pair = plan.steps[k].closest_pair;
    }
  return out;
}

}  // namespace swivel
