// The ψ-independent analysis of every point of a path: the IK forms, the
// exact arcs of the configurations in play, and what the metric needs.
#pragma once

#include <vector>

#include "analysis/redundancy/arcs.hpp"
#include "analysis/studies/feasibility.hpp"
#include "analysis/studies/metric.hpp"
#include "analysis/studies/path.hpp"

namespace swivel {

struct PathAnalysis {
  std::vector<SwivelForms> forms;
  std::vector<int> configurations;             // the gc in play
  std::vector<std::array<ConfigurationArcs, 8>> arcs;  // [point][gc], filled for `configurations`
  std::vector<MetricPoint> metric_points;      // [point]: P_M for M and c_TOT
  std::vector<std::array<double, 8>> sigma_max;  // [point][gc], CTot only
  int first_unreachable = -1;                  // -1: every point is reachable
  // Beyond the arcs' joint limits (issue 15): every state metric_at and
  // metric_sample_at give a value for is admitted by it (collisions,
  // conditioning); the limit margin is already in `robot`'s limits.
  Feasibility feasibility;
  bool reachable() const { return first_unreachable < 0; }
};

// Stops at the first unreachable point (later points are left empty).
PathAnalysis analyze_path(const Robot& robot, const Path& path, const std::vector<int>& configurations,
                          PsiReference ref, const Metric& metric, const Feasibility& feasibility = {});

// The metric at (point k, gc, ψ), or nothing where q(ψ) is outside the
// limits, not admitted by a.feasibility, or the metric is undefined.
std::optional<double> metric_at(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k, int gc,
                                double psi);
// The same without a.feasibility's test: for callers that test the states
// they keep, lazily (the planner, planner.cpp).
std::optional<double> metric_within_limits(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k,
                                           int gc, double psi);

// q(ψ) of configuration gc at point k with the metric there (metric_at).
struct MetricSample {
  Joints q = Joints::Zero();
  std::optional<double> value;
};
MetricSample metric_sample_at(const Robot& robot, const PathAnalysis& a, const Metric& metric, int k, int gc,
                              double psi);

}  // namespace swivel
