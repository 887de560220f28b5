// The figure a path study maximises along the path.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "analysis/redundancy/intervals.hpp"
#include "analysis/model/robot.hpp"
#include "analysis/studies/feasibility.hpp"

namespace swivel {

enum class MetricKind {
  KXX,        // K(0,0), the seed's k11 (seed 000 §5), N/m
  KU,         // 1/(uᵀ C_tt u) along a direction u, N/m (docs/stiffness.md)
  Yoshikawa,  // √det(J Jᵀ) of the whole Jacobian (seed 001 §3.2)
  M,          // seed 001's capacity toward the next point (eq. (3.32)), m/s per rad/s
  CTot,       // seed 001's c_TOT (eq. (4.10)) with priority p
  Clearance,  // the arm's smallest distance to itself and the cell, m (issue 15; needs an environment)
};

struct Metric {
  MetricKind kind = MetricKind::KXX;
  Vec3 direction = Vec3::UnitX();  // KU
  double priority = 0.5;           // CTot: p ∈ [0, 1]
};

std::string metric_name(const Metric& m);  // "k_xx", "k_u", ...
std::string metric_unit(const Metric& m);  // "N/m", "", ...

// What the metric may need besides q at a path point.
struct MetricPoint {
  Vec3 next_wrist = Vec3::Zero();  // M and CTot: P_M, the wrist centre of the next point
  double sigma_max = 0;            // CTot: σ_MAX of this configuration (seed 001 eq. (4.7))
  const ArmCollision* collision = nullptr;  // Clearance: the environment (undefined without)
};

// Joint i+1's feasible ψ for one configuration (analysis/redundancy/arcs.hpp:
// ConfigurationArcs::joint), which c_G of CTot needs.
using JointArcs = std::array<IntervalSet, 7>;

// The metric of q (at swivel angle psi, for CTot), or nothing where it is
// undefined: a singular K for KXX, a rigid direction (infinite k_u) for KU,
// P_M at the wrist for M and CTot. Without `joint_arcs`, CTot is undefined.
std::optional<double> evaluate_metric(const Robot& robot, const Joints& q, double psi, const Metric& m,
                                      const MetricPoint& at);
std::optional<double> evaluate_metric(const Robot& robot, const Joints& q, double psi, const Metric& m,
                                      const MetricPoint& at, const JointArcs& joint_arcs);

}  // namespace swivel
