#include "analysis/studies/metric.hpp"

#include <cmath>

#include "analysis/metrics/indices.hpp"
#include "analysis/metrics/manipulability.hpp"
#include "analysis/metrics/stiffness.hpp"

namespace swivel {

std::string metric_name(const Metric& m) {
  switch (m.kind) {
    case MetricKind::KXX: return "k_xx";
    case MetricKind::KU: return "k_u";
    case MetricKind::Yoshikawa: return "yoshikawa";
    case MetricKind::M: return "M";
    case MetricKind::CTot: return "c_tot";
    case MetricKind::Clearance: return "clearance";
  }
  return "";
}

std::string metric_unit(const Metric& m) {
  switch (m.kind) {
    case MetricKind::KXX:
    case MetricKind::KU: return "N/m";
    case MetricKind::M: return "m/rad";
    case MetricKind::Clearance: return "m";
    default: return "";
  }
}

namespace {

// joint_arcs: null where the caller has none (CTot is then undefined).
std::optional<double> metric_of(const Robot& robot, const Joints& q, double psi, const Metric& m, const MetricPoint& at,
                                const JointArcs* joint_arcs) {
  switch (m.kind) {
    case MetricKind::KXX: {
      const CartesianStiffness s = cartesian_stiffness(robot, q);
      if (s.singular) return std::nullopt;
      return k_xx(s);
    }
    case MetricKind::KU: {
      const double k = stiffness_along(cartesian_stiffness(robot, q), m.direction);
      if (!std::isfinite(k)) return std::nullopt;
      return k;
    }
    case MetricKind::Yoshikawa: return manipulability(robot, q).whole.yoshikawa;
    case MetricKind::M: {
      const Manipulability mp = manipulability(robot, q);
      if ((at.next_wrist - mp.wrist).norm() < 1e-12) return std::nullopt;
      return capacity_toward(mp, at.next_wrist);
    }
    case MetricKind::CTot: {
      if (!joint_arcs) return std::nullopt;
      const Manipulability mp = manipulability(robot, q);
      if ((at.next_wrist - mp.wrist).norm() < 1e-12) return std::nullopt;
      const double c_g = joint_limit_indices(robot, *joint_arcs, q, psi).all;
      const double c_m = manipulability_index(capacity_toward(mp, at.next_wrist), at.sigma_max);
      return total_index(c_g, c_m, m.priority);
    }
    case MetricKind::Clearance: {
      if (!at.collision) return std::nullopt;
      const double d = at.collision->clearance(q);
      if (!std::isfinite(d)) return std::nullopt;
      return d;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> evaluate_metric(const Robot& robot, const Joints& q, double psi, const Metric& m,
                                      const MetricPoint& at) {
  return metric_of(robot, q, psi, m, at, nullptr);
}

std::optional<double> evaluate_metric(const Robot& robot, const Joints& q, double psi, const Metric& m,
                                      const MetricPoint& at, const JointArcs& joint_arcs) {
  return metric_of(robot, q, psi, m, at, &joint_arcs);
}

}  // namespace swivel
