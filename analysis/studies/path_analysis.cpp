#include "analysis/studies/path_analysis.hpp"

#include "analysis/kinematics/kinematics.hpp"
#include "analysis/metrics/manipulability.hpp"

namespace swivel {

PathAnalysis analyze_path(const Robot& robot, const Path& path, const std::vector<int>& configurations,
                          PsiReference ref, const Metric& metric, const Feasibility& feasibility) {
  PathAnalysis a;
  a.configurations = configurations;
  a.feasibility = feasibility;
  const size_t n = path.poses.size();
  a.forms.resize(n);
  a.arcs.resize(n);
  a.metric_points.resize(n);
  a.sigma_max.assign(n, {});
  for (size_t k = 0; k < n; ++k) {
    a.forms[k] = swivel_forms(robot, path.poses[k], ref);
    if (a.forms[k].reach != Reach::Ok) {
      a.first_unreachable = int(k);
      return a;
    }
    for (int gc : configurations) a.arcs[k][gc] = configuration_arcs(robot, a.forms[k], gc);
  }
  // M and c_TOT look toward the next wrist centre (seed 001 eq. (3.13));
  // the last point continues the last segment's direction.
  for (size_t k = 0; k < n; ++k) {
    Vec3 next;
    if (k + 1 < n)
      next = a.forms[k + 1].wrist;
    else if (n > 1)
      next = a.forms[k].wrist + (a.forms[k].wrist - a.forms[k - 1].wrist);
    else
      next = a.forms[k].wrist + path.poses[k].R.col(2);
    a.metric_points[k].next_wrist = next;
  }
  if (metric.kind == MetricKind::CTot) {
    // σ_MAX (seed 001 eq. (4.7)): the largest major semi-axis of the position
    // ellipsoid over the feasible ψ of the configuration, sampled at 1°.
    for (size_t k = 0; k < n; ++k)
      for (int gc : configurations) {
        double best = 0;
        for (int i = 0; i < 360; ++i) {
          const double psi = -kPi + i * (2 * kPi / 360);
          if (!contains(a.arcs[k][gc].all, psi)) continue;
          best = std::max(best, manipulability(robot, joints_at(robot, a.forms[k], psi, gc).q).position.sigma[0]);
        }
        a.sigma_max[k][gc] = best;
      }
  }
  return a;
}

namespace {

std::optional<double> metric_of(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k, int gc,
                                double psi, const IkSolution& s, bool test = true) {
  if (!s.within_limits) return std::nullopt;
  if (test && a.feasibility.active() && !a.feasibility.admits(robot, s.q)) return std::nullopt;
  MetricPoint mp = a.metric_points[k];
  mp.sigma_max = a.sigma_max[k][gc];
  mp.collision = a.feasibility.collision.get();
  return evaluate_metric(robot, s.q, psi, metric, mp, a.arcs[k][gc].joint);
}

}  // namespace

std::optional<double> metric_at(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k, int gc,
                                double psi) {
  return metric_of(robot, a, metric, k, gc, psi, joints_at(robot, a.forms[k], psi, gc));
}

std::optional<double> metric_within_limits(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k,
                                           int gc, double psi) {
  return metric_of(robot, a, metric, k, gc, psi, joints_at(robot, a.forms[k], psi, gc), false);
}

MetricSample metric_sample_at(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k, int gc,
                              double psi) {
  const IkSolution s = joints_at(robot, a.forms[k], psi, gc);
  return {s.q, metric_of(robot, a, metric, k, gc, psi, s)};
}

}  // namespace swivel
