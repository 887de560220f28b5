#include "analysis/studies/feasibility.hpp"

#include <cmath>

#include "analysis/core/input_error.hpp"
#include "analysis/metrics/manipulability.hpp"

namespace swivel {

Blocked Feasibility::test(const Robot& robot, const Joints& q, std::string* pair) const {
  if (constraints.min_condition > 0 && !(manipulability(robot, q).whole.inverse_condition >= constraints.min_condition))
    return Blocked::Constraint;
  if (collision && collision->collides(q, constraints.min_clearance_m, pair)) return Blocked::Collision;
  return Blocked::None;
}

Robot with_limit_margin(const Robot& robot, double margin_rad) {
  Robot r = robot;
  if (margin_rad <= 0) return r;
  for (int i = 0; i < 7; ++i) {
    r.lower_rad[i] += margin_rad;
    r.upper_rad[i] -= margin_rad;
    if (!(r.lower_rad[i] < r.upper_rad[i]))
      throw InputError("the margin leaves joint " + std::to_string(i + 1) + " no range");
  }
  return r;
}

}  // namespace swivel
